// Pairs colour and depth images by their stamps (nearest within a tolerance) and decodes each
// pair with the latest CameraInfo into an RgbdFrameData: what the live subscriber and the bag
// reader share. Internal to robot/ros (includes ROS). Not thread-safe: the caller serialises.
#pragma once

#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <deque>
#include <optional>

#include "robot/ros/rgbd_subscriber.h"

namespace slamm::ros1 {

class RgbdPairer {
 public:
  RgbdPairer(RgbdTopics topics, double tolerance_s) : topics_(std::move(topics)), tolerance_(tolerance_s) {}

  // Each returns the frame this message completes, if it completes one; unpaired images are
  // kept (the last few per topic). Throw RgbdTopicError when a pair cannot be decoded.
  std::optional<RgbdFrameData> add_colour(sensor_msgs::ImageConstPtr msg);
  std::optional<RgbdFrameData> add_depth(sensor_msgs::ImageConstPtr msg);
  std::optional<RgbdFrameData> add_info(sensor_msgs::CameraInfoConstPtr msg);

  const RgbdTopics& topics() const { return topics_; }

 private:
  std::optional<RgbdFrameData> pair();
  RgbdFrameData decode(const sensor_msgs::Image& colour, const sensor_msgs::Image& depth) const;

  RgbdTopics topics_;
  double tolerance_;
  std::deque<sensor_msgs::ImageConstPtr> colour_, depth_;
  sensor_msgs::CameraInfoConstPtr info_;
};

}  // namespace slamm::ros1
