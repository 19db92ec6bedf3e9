#include "tests/support/analytic_scene.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace slamm::test {

double Scene::sdf(const Eigen::Vector3d& p) const {
  double d = 0.3 - p.y();
  for (const auto& s : spheres) d = std::min(d, (p - s.c).norm() - s.r);
  return d;
}

std::optional<double> Scene::depth(const Eigen::Vector3d& ray) const {
  std::optional<double> best;
  if (ray.y() > 0) best = 0.3 / ray.y();
  const Eigen::Vector3d u = ray.normalized();
  for (const auto& s : spheres) {
    const double b = u.dot(s.c), c = s.c.squaredNorm() - s.r * s.r, disc = b * b - c;
    if (disc < 0) continue;
    const double t = b - std::sqrt(disc);
    if (t <= 0) continue;
    const double z = t * u.z();
    if (!best || z < *best) best = z;
  }
  return best;
}

Scene random_scene(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Scene scene;
  for (int i = 0; i < 3; ++i) {
    const double r = 0.08 + 0.1 * u(rng);
    scene.spheres.push_back({{-0.35 + 0.7 * u(rng), 0.3 - r, 0.9 + 0.5 * u(rng)}, r});
  }
  return scene;
}

TsdfGrid analytic_grid(const Scene& scene, int n, double side, const Pose& world_from_volume) {
  TsdfGrid grid(n, side / n, 4.0 * side / n);
  grid.world_from_volume = world_from_volume;
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const Eigen::Vector3d p = world_from_volume * (Eigen::Vector3d(x + 0.5, y + 0.5, z + 0.5) * grid.voxel_size);
        const double d = scene.sdf(p);
        if (d < -grid.truncation) continue;
        const std::size_t i = grid.index(x, y, z);
        grid.tsdf[i] = static_cast<float>(std::clamp(d / grid.truncation, -1.0, 1.0));
        grid.weight[i] = 1.0f;
        // A smooth texture so intensity has gradients everywhere. Not periodic: sin(48x)cos(41z)
        // alone repeats under a shift of (pi/48, pi/41), and a floor-only view then has a second,
        // aliased photometric minimum 10 cm away (a seed found it); the second wave breaks that.
        const double shade = 0.5 + 0.2 * std::sin(p.x() * 48.0) * std::cos(p.z() * 41.0) +
                             0.15 * std::sin(13.7 * p.x() - 21.3 * p.z() + 1.1 * p.y() + 0.4);
        const auto v = static_cast<std::uint32_t>(std::lround(255.0 * shade));
        grid.rgba[i] = 0xff000000u | v | (v << 8) | ((255u - v) << 16);
      }
    }
  }
  return grid;
}

}  // namespace slamm::test
