#include "robot/planning/target_box.h"

#include <cmath>

namespace slamm::planning {

double TargetBox::half_extent_along(const Eigen::Vector3d& unit) const {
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
