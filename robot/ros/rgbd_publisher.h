// Publishes RGB-D frames on ROS as a driver does: rgb8 colour, 16UC1 depth in millimetres (0 =
// no reading) registered to the colour camera, and its CameraInfo (plumb_bob, no distortion),
// all three with one stamp and frame id. `slamm sim --ros` publishes the simulated head camera
// through it. The frame is given as plain arrays: robot/ knows no host image types.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "robot/ros/rgbd_topics.h"

namespace slamm::ros1 {

struct RgbdFrameView {
  int width = 0, height = 0;
  const std::uint32_t* rgba = nullptr;      // RGBA8 packed, R in the low byte, row-major
  const std::uint16_t* depth_mm = nullptr;  // row-major
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double stamp = 0;                         // s on the ROS clock; 0 = now
};

class RgbdPublisher {
 public:
  // Needs join_ros_graph() first.
  explicit RgbdPublisher(const RgbdTopics& topics = {}, std::string frame_id = kCameraFrameId);
  ~RgbdPublisher();
  RgbdPublisher(const RgbdPublisher&) = delete;
  RgbdPublisher& operator=(const RgbdPublisher&) = delete;

  void publish(const RgbdFrameView& frame);
  // Subscribers on the colour topic (nobody listening: the caller may skip rendering).
  int subscribers() const;

 private:
  struct Wire;
  std::unique_ptr<Wire> wire_;
};

}  // namespace slamm::ros1
