#include "robot/ros/rgbd_publisher.h"

#include <ros/ros.h>

#include <stdexcept>

#include "robot/ros/rgbd_messages.h"

namespace slamm::ros1 {

struct RgbdPublisher::Wire {
  ros::NodeHandle nh;
  ros::Publisher rgb, depth, info;
  std::string frame_id;
};

RgbdPublisher::RgbdPublisher(const RgbdTopics& topics, std::string frame_id) : wire_(std::make_unique<Wire>()) {
  if (!ros::isInitialized()) throw std::runtime_error("RgbdPublisher: join_ros_graph() was not called");
  wire_->rgb = wire_->nh.advertise<sensor_msgs::Image>(topics.rgb, 2);
  wire_->depth = wire_->nh.advertise<sensor_msgs::Image>(topics.depth, 2);
  wire_->info = wire_->nh.advertise<sensor_msgs::CameraInfo>(topics.info, 2);
  wire_->frame_id = std::move(frame_id);
}

RgbdPublisher::~RgbdPublisher() = default;

int RgbdPublisher::subscribers() const { return static_cast<int>(wire_->rgb.getNumSubscribers()); }

void RgbdPublisher::publish(const RgbdFrameView& f) {
  if (f.width <= 0 || f.height <= 0 || !f.rgba || !f.depth_mm)
    throw std::invalid_argument("RgbdPublisher: an empty frame");
  std_msgs::Header header;
  header.stamp = f.stamp > 0 ? ros::Time(f.stamp) : ros::Time::now();
  header.frame_id = wire_->frame_id;

  const sensor_msgs::Image rgb = encode_colour(f, header);
  const sensor_msgs::Image depth = encode_depth(f, header);
  const sensor_msgs::CameraInfo info = encode_camera_info(f, header);
  wire_->info.publish(info);
  wire_->rgb.publish(rgb);
  wire_->depth.publish(depth);
}

}  // namespace slamm::ros1
