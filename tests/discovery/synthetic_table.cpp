#include "tests/discovery/synthetic_table.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <optional>

#include "tests/support/look_at.h"

namespace slamm::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Entry distance of the ray into the box (slab method), when it hits.
std::optional<double> hit_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  double near = 0, far = kInf;
  for (int a = 0; a < 3; ++a) {
    const double t0 = (kBoxMin[a] - o[a]) / d[a], t1 = (kBoxMax[a] - o[a]) / d[a];
    near = std::max(near, std::min(t0, t1));
    far = std::min(far, std::max(t0, t1));
  }
  if (near > far) return std::nullopt;
  return near;
}

// Label and distance of the plane the ray meets: the table top where it is, else the floor.
std::pair<int, double> hit_planes(const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const double t_table = -o.z() / d.z();
  const Eigen::Vector3d p = o + t_table * d;
  if (std::abs(p.x()) <= 0.5 && std::abs(p.y()) <= 0.5) {
    const bool patch = p.x() >= 0.15 && p.x() <= 0.3 && std::abs(p.y()) <= 0.1;
    return {patch ? kTablePatch : kTable, t_table};
  }
  const double t_floor = (-0.75 - o.z()) / d.z();
  const Eigen::Vector3d q = o + t_floor * d;
  const bool patch = std::abs(q.x()) <= 0.1 && q.y() >= 1.7 && q.y() <= 1.9;
  return {patch ? kFloorPatch : kFloor, t_floor};
}

const cv::Vec3b kColours[] = {{0, 0, 0}, {60, 110, 160}, {0, 0, 200}, {90, 90, 90}, {200, 200, 200}, {240, 240, 240}};

}  // namespace

SyntheticTable synthetic_table(const std::vector<Eigen::Vector3d>& camera_centres, double noise_m, std::mt19937& rng) {
  SyntheticTable s;
  s.video.K = Intrinsics{262.5f, 262.5f, 159.5f, 119.5f, kWidth, kHeight};
  std::normal_distribution<double> noise(0, noise_m);
  for (const Eigen::Vector3d& c : camera_centres) {
    discovery::DiscoveryFrame f;
    f.T_wc = look_at(c, Eigen::Vector3d(0, 0, 0.04));
    f.bgr.create(kHeight, kWidth);
    f.depth.create(kHeight, kWidth);
    cv::Mat1i labels(kHeight, kWidth);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const Eigen::Vector3d ray_c((x - 159.5) / 262.5, (y - 119.5) / 262.5, 1.0);  // z = 1: t is depth
        const Eigen::Vector3d d = f.T_wc.linear() * ray_c;
        auto [label, t] = hit_planes(c, d);
        if (const auto tb = hit_box(c, d); tb && *tb < t) {
          label = kBox;
          t = *tb;
        }
        labels(y, x) = label;
        f.bgr(y, x) = kColours[label];
        f.depth(y, x) = static_cast<float>(t + (noise_m > 0 ? noise(rng) : 0.0));
      }
    s.video.frames.push_back(f);
    s.labels.push_back(labels);
  }
  return s;
}

}  // namespace slamm::test
