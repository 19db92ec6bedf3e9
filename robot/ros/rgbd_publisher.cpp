#include "robot/ros/rgbd_publisher.h"

#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/image_encodings.h>

#include <cstring>
#include <stdexcept>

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
  const auto w = static_cast<std::size_t>(f.width), h = static_cast<std::size_t>(f.height);
  std_msgs::Header header;
  header.stamp = f.stamp > 0 ? ros::Time(f.stamp) : ros::Time::now();
  header.frame_id = wire_->frame_id;

  sensor_msgs::Image rgb;
  rgb.header = header;
  rgb.width = static_cast<std::uint32_t>(w);
  rgb.height = static_cast<std::uint32_t>(h);
  rgb.encoding = sensor_msgs::image_encodings::RGB8;
  rgb.step = static_cast<std::uint32_t>(3 * w);
  rgb.data.resize(3 * w * h);
  for (std::size_t i = 0; i < w * h; ++i) {
    const std::uint32_t p = f.rgba[i];
    rgb.data[3 * i + 0] = static_cast<std::uint8_t>(p & 0xFFu);
    rgb.data[3 * i + 1] = static_cast<std::uint8_t>((p >> 8) & 0xFFu);
    rgb.data[3 * i + 2] = static_cast<std::uint8_t>((p >> 16) & 0xFFu);
  }

  sensor_msgs::Image depth;
  depth.header = header;
  depth.width = rgb.width;
  depth.height = rgb.height;
  depth.encoding = sensor_msgs::image_encodings::TYPE_16UC1;
  depth.is_bigendian = 0;  // ROS's wire and x86 alike
  depth.step = static_cast<std::uint32_t>(2 * w);
  depth.data.resize(2 * w * h);
  std::memcpy(depth.data.data(), f.depth_mm, depth.data.size());

  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = rgb.width;
  info.height = rgb.height;
  info.distortion_model = "plumb_bob";
  info.D = {0, 0, 0, 0, 0};
  info.K = {f.fx, 0, f.cx, 0, f.fy, f.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {f.fx, 0, f.cx, 0, 0, f.fy, f.cy, 0, 0, 0, 1, 0};

  wire_->info.publish(info);
  wire_->rgb.publish(rgb);
  wire_->depth.publish(depth);
}

}  // namespace slamm::ros1
