// Joining the ROS1 graph, once per process. ROS keeps one node per process (ros::init may run
// only once), so every ROS-facing part of slamm - the robot backend, the simulated Baxter, the
// camera - shares it. No ROS type appears here: the rest of slamm is C++20 and calls this.
#pragma once

#include <string>

namespace slamm::ros1 {

// Initialises the process's node as `name` (the first call's name wins) and waits up to
// `master_timeout_s` for the master named by ROS_MASTER_URI. Throws std::runtime_error with a
// one-line message naming the URI when no master answers. slamm handles SIGINT itself
// (host/core/interrupt.h), so ROS installs no signal handler.
void join_ros_graph(const std::string& name, double master_timeout_s = 5.0);

// True while the node is up: joined and not shut down (ros::ok()).
bool ros_graph_ok();

// The master this process talks to (ROS_MASTER_URI, or ROS's default).
std::string ros_master_uri();

// Seconds on the ROS clock (what message stamps carry). Needs join_ros_graph() first.
double ros_time_now();

}  // namespace slamm::ros1
