#include "robot/planning/target_box.h"

#include <algorithm>
#include <cmath>

namespace slamm::planning {

double TargetBox::half_extent_along(const Eigen::Vector3d& unit) const {
  if (round()) {
    // Round about its up axis (or a sphere): a box's support would be sqrt(2) too wide between
    // its axes, and a grasp across them would be judged too wide for the fingers.
    if (*kind == sim::ShapeKind::kSphere) return extents.maxCoeff() / 2;
    const int up = up_axis();
    const double along_up = unit.dot(axis(up));
    const double radius = std::max(extents[(up + 1) % 3], extents[(up + 2) % 3]) / 2;
    return std::sqrt(std::max(0.0, 1 - along_up * along_up)) * radius + std::abs(along_up) * extents[up] / 2;
  }
  double h = 0;
  for (int i = 0; i < 3; ++i) h += std::abs(unit.dot(axis(i))) * extents[i] / 2;
  return h;
}

int TargetBox::up_axis() const {
  int best = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(axis(i).z()) > std::abs(axis(best).z())) best = i;
  }
  return best;
}

bool TargetBox::round() const {
  if (!kind || *kind == sim::ShapeKind::kBox) return false;
  return *kind == sim::ShapeKind::kSphere || up_axis() == 2;
}

std::array<Eigen::Vector3d, 2> TargetBox::horizontal_axes() const {
  const int up = up_axis();
  std::array<Eigen::Vector3d, 2> out;
  int k = 0;
  for (int i = 0; i < 3; ++i) {
    if (i == up) continue;
    Eigen::Vector3d a = axis(i);
    a.z() = 0;
    // A box axis pointing straight up has no horizontal direction; use the world's instead.
    out[static_cast<std::size_t>(k)] =
        a.norm() > 1e-6 ? Eigen::Vector3d(a.normalized()) : Eigen::Vector3d::Unit(k);
    ++k;
  }
  return out;
}

TargetBox target_box(const ObjectEstimate& e, const Eigen::Isometry3d& T_base_world) {
  return {T_base_world * e.T_world_object, e.extents, e.kind};
}

}  // namespace slamm::planning
