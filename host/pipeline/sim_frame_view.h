// A simulated camera frame as the plain view robot/ros publishes (`slamm sim --ros`) and records
// (`slamm sim --out-bag`). Header-only: robot/ros/rgbd_publisher.h names no ROS type.
#pragma once

#include "host/sim/scene_renderer.h"
#include "robot/ros/rgbd_publisher.h"

namespace slamm {

// `stamp`: seconds on the ROS clock (0: the publisher's now).
inline ros1::RgbdFrameView rgbd_view(const SimFrame& f, double stamp) {
  ros1::RgbdFrameView view;
  view.width = f.rgba.width;
  view.height = f.rgba.height;
  view.rgba = f.rgba.pixels.data();
  view.depth_mm = f.depth_mm.pixels.data();
  view.fx = f.intrinsics.fx;
  view.fy = f.intrinsics.fy;
  view.cx = f.intrinsics.cx;
  view.cy = f.intrinsics.cy;
  view.stamp = stamp;
  return view;
}

}  // namespace slamm
