// Back-projection of a pixel with a depth into the camera frame: p_c = z K^-1 (x, y, 1).
#pragma once

#include <Eigen/Core>

#include "host/core/intrinsics.h"

namespace slamm {

inline Eigen::Vector3d camera_point(const Intrinsics& k, int x, int y, double z) {
  return {(x - double{k.cx}) / double{k.fx} * z, (y - double{k.cy}) / double{k.fy} * z, z};
}

}  // namespace slamm
