// The camera backend (issue 7): a live RGB-D camera on ROS (robot/ros/rgbd_subscriber.h) as
// the frames every verb reads from disk (io::RgbdFrame, depth in millimetres: depth_scale 0.001),
// checked as a data set's frames are. Built with ROS only (SLAMM_WITH_ROS).
#pragma once

#include <memory>
#include <optional>

#include "host/core/intrinsics.h"
#include "host/io/rgbd_dataset.h"
#include "robot/ros/rgbd_subscriber.h"

namespace slamm::io {

class RosCamera {
 public:
  // Needs ros1::join_ros_graph() first. Waits up to `first_frame_s` for the first frame, whose
  // CameraInfo gives the intrinsics; throws InputError naming the colour topic when none comes,
  // or the topic that delivered something unreadable.
  explicit RosCamera(const ros1::RgbdTopics& topics = {}, double first_frame_s = 10);

  const Intrinsics& intrinsics() const noexcept { return intrinsics_; }
  double depth_scale() const noexcept { return 0.001; }

  // The next frame (the first one first), waiting up to `timeout_s`; nullopt when none came.
  // Throws InputError when a frame's size disagrees with the intrinsics or its depth is all zero.
  std::optional<RgbdFrame> next(double timeout_s);

 private:
  RgbdFrame to_frame(ros1::RgbdFrameData&& f);

  ros1::RgbdSubscriber subscriber_;
  Intrinsics intrinsics_;
  std::optional<RgbdFrame> first_;
  std::size_t count_ = 0;
};

}  // namespace slamm::io
