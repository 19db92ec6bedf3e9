#include "robot/ros/run_status_publisher.h"

#include <ros/ros.h>
#include <std_msgs/String.h>
#include <tf2_msgs/TFMessage.h>

namespace slamm::ros1 {

struct RunStatusPublisher::Wire {
  ros::NodeHandle nh;
  ros::Publisher status, tf;
};

RunStatusPublisher::RunStatusPublisher() : wire_(std::make_unique<Wire>()) {
  wire_->status = wire_->nh.advertise<std_msgs::String>(kRunStatusTopic, 10, /*latch=*/true);
  wire_->tf = wire_->nh.advertise<tf2_msgs::TFMessage>("/tf", 100);
}

RunStatusPublisher::~RunStatusPublisher() = default;

void RunStatusPublisher::status(const std::string& json) {
  std_msgs::String m;
  m.data = json;
  wire_->status.publish(m);
}

void RunStatusPublisher::transform(const std::string& child, const Eigen::Isometry3d& T) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = ros::Time::now();
  t.header.frame_id = kRobotBaseFrame;
  t.child_frame_id = child;
  t.transform.translation.x = T.translation().x();
  t.transform.translation.y = T.translation().y();
  t.transform.translation.z = T.translation().z();
  const Eigen::Quaterniond q(T.linear());
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  tf2_msgs::TFMessage m;
  m.transforms.push_back(t);
  wire_->tf.publish(m);
}

}  // namespace slamm::ros1
