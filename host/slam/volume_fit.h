// Where to put the scene's TSDF S_0 when nothing says: a cube around the first frame's points
// (in the world frame), 20 % larger plus 20 cm so that the camera's motion keeps the scene inside.
#pragma once

#include <cstdint>
#include <optional>

#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/slam/preprocess_params.h"
#include "host/slam/tsdf_volume.h"

namespace slamm {

struct VolumeFit {
  int resolution = 256;
  std::optional<double> side;  // metres; default: fit the points, at most 6 m
  // Points farther than this are left out of the fit (default: the preprocessor's max depth):
  // a table-top run ignores the floor and walls behind the table.
  std::optional<double> max_depth;
};

// Raw depth in units of pre.depth_scale, seen from world_from_camera.
TsdfVolumeConfig fit_volume(const Image<std::uint16_t>& depth, const Intrinsics& k, const Pose& world_from_camera,
                            const PreprocessParams& pre, const VolumeFit& fit = {});

}  // namespace slamm
