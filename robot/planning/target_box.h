// The object to manipulate as grasp and poke generation see it: its bounding box in the
// robot's base frame (pose of the centre, full extents) and its shape kind when known. The
// box's axis nearest to vertical is its "up"; round kinds stand along the box's z.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>

#include "robot/planning/planning_scene.h"

namespace slamm::planning {

struct TargetBox {
  Eigen::Isometry3d T_base_box = Eigen::Isometry3d::Identity();
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();
  std::optional<sim::ShapeKind> kind;

  Eigen::Vector3d centre() const { return T_base_box.translation(); }
  Eigen::Vector3d axis(int i) const { return T_base_box.linear().col(i); }
  // Half the box's extent along a unit direction (its support distance from the centre; for a
  // round kind, the round shape's).
  double half_extent_along(const Eigen::Vector3d& unit) const;
  // Index of the box axis most aligned with the base's z.
  int up_axis() const;
  // True for kinds that look the same from every horizontal direction (cylinder, sphere,
  // capsule standing upright).
  bool round() const;
  // Base-frame height of the top and bottom of the box.
  double top_z() const { return centre().z() + half_extent_along(Eigen::Vector3d::UnitZ()); }
  double bottom_z() const { return centre().z() - half_extent_along(Eigen::Vector3d::UnitZ()); }
  // The two box axes other than up, projected onto the horizontal plane and normalised.
  std::array<Eigen::Vector3d, 2> horizontal_axes() const;
};

TargetBox target_box(const ObjectEstimate& estimate, const Eigen::Isometry3d& T_base_world);

}  // namespace slamm::planning
