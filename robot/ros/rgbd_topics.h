// The topics an RGB-D camera speaks on ROS: colour, depth registered to it, and the colour
// camera's CameraInfo. The defaults are the openni/freenect drivers' names (what a Kinect on a
// Baxter's head publishes); every name can be changed on both ends.
#pragma once

#include <string>

namespace slamm::ros1 {

// The frame id slamm's simulated head camera stamps its images with (the description's link).
inline constexpr const char* kCameraFrameId = "head_rgbd_camera";

struct RgbdTopics {
  std::string rgb = "/camera/rgb/image_color";
  std::string depth = "/camera/depth_registered/image_raw";
  std::string info = "/camera/rgb/camera_info";
};

}  // namespace slamm::ros1
