#include "host/slam/volume_fit.h"

#include <algorithm>

namespace slamm {

TsdfVolumeConfig fit_volume(const Image<std::uint16_t>& depth, const Intrinsics& k, const Pose& pose,
                            const PreprocessParams& pre, const VolumeFit& fit) {
  const double max_depth = std::min(double{pre.max_depth}, fit.max_depth.value_or(double{pre.max_depth}));
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (int y = 0; y < k.height; y += 4) {
    for (int x = 0; x < k.width; x += 4) {
      const double z = depth.at(x, y) * double{pre.depth_scale};
      if (z < double{pre.min_depth} || z > max_depth) continue;
      const Eigen::Vector3d p = pose * Eigen::Vector3d((x - double{k.cx}) / double{k.fx} * z,
                                                       (y - double{k.cy}) / double{k.fy} * z, z);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  TsdfVolumeConfig config;
  config.resolution = fit.resolution;
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  config.side = fit.side ? *fit.side : std::min(6.0, (hi - lo).maxCoeff() * 1.2 + 0.2);
  config.world_from_volume = Pose(Eigen::Translation3d(centre - Eigen::Vector3d::Constant(config.side / 2)));
  return config;
}

}  // namespace slamm
