// Back-projection of a discovery frame's pixels into the world frame: p_w = T_wc d K^-1 (u, v, 1).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "host/core/back_projection.h"
#include "host/core/intrinsics.h"
#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

// The world point seen at pixel (x, y), or nothing where the depth is invalid (0).
inline std::optional<Eigen::Vector3d> world_point(const DiscoveryFrame& frame, const Intrinsics& k, int x, int y) {
  const double z = double{frame.depth(y, x)};
  if (!(z > 0)) return std::nullopt;
  return frame.T_wc * camera_point(k, x, y, z);
}

}  // namespace slamm::discovery
