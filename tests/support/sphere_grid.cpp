#include "tests/support/sphere_grid.h"

#include <algorithm>
#include <cmath>

namespace slamm::test {

Pose random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Vector6d twist;
  for (int i = 0; i < 6; ++i) twist[i] = u(rng);
  return exp_se3(twist);
}

glm::dvec4 colour_ramp(const Eigen::Vector3d& p_volume, double side) {
  const Eigen::Vector3d s = p_volume / side;
  return {255.0 * s.x(), 255.0 * s.y(), 255.0 * (1.0 - s.z()), 64.0 + 191.0 * s.x()};
}

std::uint32_t pack_rgba(const glm::dvec4& c) {
  std::uint32_t out = 0;
  for (int i = 0; i < 4; ++i) {
    const auto v = static_cast<std::uint32_t>(std::clamp(std::lround(c[i]), 0L, 255L));
    out |= v << (8 * i);
  }
  return out;
}

Sphere make_sphere(std::mt19937& rng, int n, double radius) {
  const double side = 1.0;
  const double voxel = side / n;
  Sphere s{TsdfGrid(n, voxel, 3 * voxel), {}, radius};
  std::uniform_real_distribution<double> offset(-0.1, 0.1);
  const Eigen::Vector3d centre(0.5 + offset(rng), 0.5 + offset(rng), 0.5 + offset(rng));
  s.grid.world_from_volume = random_pose(rng);
  s.centre_world = s.grid.world_from_volume * centre;
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const Eigen::Vector3d p =
            (Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5)) * voxel;
        const std::size_t i = s.grid.index(x, y, z);
        s.grid.tsdf[i] = static_cast<float>(
            std::clamp(((p - centre).norm() - radius) / s.grid.truncation, -1.0, 1.0));
        s.grid.weight[i] = 1.0f;
        s.grid.rgba[i] = pack_rgba(colour_ramp(p, side));
      }
    }
  }
  return s;
}

}  // namespace slamm::test
