// A camera pose (camera-to-world, OpenCV axes: x right, y down, z forward) at `eye` looking at
// `target`, with the image's rows level (x horizontal in the world, whose up is +z). Looking
// straight down, x is the world's y.
#pragma once

#include <Eigen/Geometry>

#include "host/core/pose.h"

namespace slamm::test {

inline Pose look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  const Eigen::Vector3d z = (target - eye).normalized();
  Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
  x = x.norm() < 1e-6 ? Eigen::Vector3d::UnitY() : x.normalized();
  Pose T = Pose::Identity();
  T.linear().col(0) = x;
  T.linear().col(1) = z.cross(x);  // image down
  T.linear().col(2) = z;
  T.translation() = eye;
  return T;
}

}  // namespace slamm::test
