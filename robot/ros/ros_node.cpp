#include "robot/ros/ros_node.h"

#include <ros/ros.h>

#include <chrono>
#include <mutex>
#include <stdexcept>
#include <thread>

namespace slamm::ros1 {

void join_ros_graph(const std::string& name, double master_timeout_s) {
  static std::once_flag once;
  std::call_once(once, [&] {
    ros::M_string remappings;
    // NoRosout: a bare `rosmaster --core` runs no rosout node; logs stay on stderr.
    ros::init(remappings, name, ros::init_options::NoSigintHandler | ros::init_options::NoRosout);
  });
  const auto until = std::chrono::steady_clock::now() +
                     std::chrono::duration<double>(master_timeout_s > 0 ? master_timeout_s : 0);
  while (!ros::master::check()) {
    if (std::chrono::steady_clock::now() >= until) {
      throw std::runtime_error("no ROS master answers at " + ros_master_uri() +
                               " (start one with `rosmaster --core`, or set ROS_MASTER_URI)");
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ros::start();
}

bool ros_graph_ok() { return ros::isInitialized() && ros::ok(); }

std::string ros_master_uri() { return ros::master::getURI(); }

double ros_time_now() { return ros::Time::now().toSec(); }

}  // namespace slamm::ros1
