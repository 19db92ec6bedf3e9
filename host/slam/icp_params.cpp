#include "host/slam/icp_params.h"

#include <cmath>
#include <numbers>

namespace slamm {

gpu::IcpPush make_icp_push(const IcpParams& params, int level, const Intrinsics& k, const Pose& ref_from_live) {
  gpu::IcpPush p{};
  const Eigen::Matrix4d m = ref_from_live.matrix();
  for (int r = 0; r < 3; ++r) {
    p.ref_from_live[r] = {static_cast<float>(m(r, 0)), static_cast<float>(m(r, 1)), static_cast<float>(m(r, 2)),
                          static_cast<float>(m(r, 3))};
  }
  p.intrinsics = {k.fx, k.fy, k.cx, k.cy};
  p.size = {static_cast<gpu::uint>(k.width), static_cast<gpu::uint>(k.height)};
  p.max_distance = params.max_distance[static_cast<std::size_t>(level)];
  p.min_normal_cos = static_cast<float>(std::cos(double{params.max_normal_angle_deg} * std::numbers::pi / 180.0));
  p.geometric_scale = 1.0f / params.sigma_geometric;
  p.photometric_scale =
      params.photometric_weight > 0 ? std::sqrt(params.photometric_weight) / params.sigma_intensity : 0.0f;
  p.huber = params.huber;
  return p;
}

}  // namespace slamm
