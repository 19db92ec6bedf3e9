#include "robot/planning/planning_scene.h"

#include "robot/sim/table_workspace.h"

#include <algorithm>
#include <limits>

#include "robot/sim/shape_geometry.h"

namespace slamm::planning {
namespace {

// The floor as a thick slab just below z = 0 (world), wide enough for any reach.
constexpr double kFloorHalfWidth = 5.0;
constexpr double kFloorThickness = 0.1;

void add_table(PlanningScene& out, const sim::Table& table, const Eigen::Isometry3d& T_base_world) {
  Obstacle t{"table", Obstacle::Kind::table, {}};
  for (const sim::PlacedBox& b : sim::table_boxes(table))
    t.parts.push_back(make_box(T_base_world * b.T_world_box, b.extents));
  out.obstacles.push_back(std::move(t));
  Eigen::Isometry3d floor = Eigen::Isometry3d::Identity();
  floor.translation() = Eigen::Vector3d(0, 0, -kFloorThickness / 2);
  out.obstacles.push_back(
      {"floor",
       Obstacle::Kind::floor,
       {make_box(T_base_world * floor,
                 Eigen::Vector3d(2 * kFloorHalfWidth, 2 * kFloorHalfWidth, kFloorThickness))}});
  out.table.T_base_top = T_base_world * table.T_world_table;
  out.table.size = table.size;
  out.workspace = sim::table_workspace(table, T_base_world.inverse());
}

}  // namespace

Convex convex_from_shape(const sim::Shape& shape, const Eigen::Isometry3d& T) {
  switch (shape.kind) {
    case sim::ShapeKind::kBox:
      return make_box(T, shape.extents);
    case sim::ShapeKind::kSphere:
      return make_sphere(T.translation(), shape.radius);
    case sim::ShapeKind::kCylinder:
      return make_cylinder(T, shape.radius, shape.length);
    case sim::ShapeKind::kCapsule: {
      const double h = std::max(0.0, shape.length / 2 - shape.radius);
      return make_capsule(T * Eigen::Vector3d(0, 0, -h), T * Eigen::Vector3d(0, 0, h),
                          shape.radius);
    }
  }
  return make_sphere(T.translation(), 0);
}

PlanningScene planning_scene_from(const sim::Scene& scene, std::string_view target) {
  PlanningScene out;
  out.T_world_base = scene.T_world_torso;
  const Eigen::Isometry3d T_base_world = scene.T_world_torso.inverse();
  add_table(out, scene.table, T_base_world);
  for (const sim::SceneObject& o : scene.objects) {
    if (o.name == target) continue;
    Obstacle ob{o.name, Obstacle::Kind::object, {}};
    for (const sim::Part& p : o.parts)
      ob.parts.push_back(
          convex_from_shape(p.shape, T_base_world * o.T_world_object * p.T_object_part));
    out.obstacles.push_back(std::move(ob));
    out.objects.push_back(estimate_from_object(o));
  }
  return out;
}

PlanningScene planning_scene_from(const Eigen::Isometry3d& T_world_base, const sim::Table& table,
                                  const std::vector<ObjectEstimate>& objects) {
  PlanningScene out;
  out.T_world_base = T_world_base;
  const Eigen::Isometry3d T_base_world = T_world_base.inverse();
  add_table(out, table, T_base_world);
  for (const ObjectEstimate& e : objects) {
    out.obstacles.push_back(obstacle_from_estimate(e, T_base_world));
    out.objects.push_back(e);
  }
  return out;
}

Obstacle obstacle_from_estimate(const ObjectEstimate& e, const Eigen::Isometry3d& T_base_world) {
  const Eigen::Isometry3d T = T_base_world * e.T_world_object;
  const double round_radius = std::max(e.extents.x(), e.extents.y()) / 2;
  Obstacle ob{e.name, Obstacle::Kind::object, {}};
  switch (e.kind.value_or(sim::ShapeKind::kBox)) {
    case sim::ShapeKind::kBox:
      ob.parts.push_back(make_box(T, e.extents));
      break;
    case sim::ShapeKind::kCylinder:
      ob.parts.push_back(make_cylinder(T, round_radius, e.extents.z()));
      break;
    case sim::ShapeKind::kSphere:
      ob.parts.push_back(make_sphere(T.translation(), e.extents.maxCoeff() / 2));
      break;
    case sim::ShapeKind::kCapsule: {
      const double h = std::max(0.0, e.extents.z() / 2 - round_radius);
      ob.parts.push_back(
          make_capsule(T * Eigen::Vector3d(0, 0, -h), T * Eigen::Vector3d(0, 0, h), round_radius));
      break;
    }
  }
  return ob;
}

ObjectEstimate estimate_from_object(const sim::SceneObject& object) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const sim::Part& p : object.parts) {
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
      hi[axis] = std::max(hi[axis], sim::support_point(p.shape, p.T_object_part, e)[axis]);
      lo[axis] = std::min(lo[axis], sim::support_point(p.shape, p.T_object_part, -e)[axis]);
    }
  }
  ObjectEstimate e;
  e.name = object.name;
  e.extents = hi - lo;
  Eigen::Isometry3d centre = Eigen::Isometry3d::Identity();
  centre.translation() = (lo + hi) / 2;
  e.T_world_object = object.T_world_object * centre;
  // A lone part in the object's axes is that primitive; anything else is known by its box.
  if (object.parts.size() == 1 &&
      object.parts.front().T_object_part.linear().isApprox(Eigen::Matrix3d::Identity()))
    e.kind = object.parts.front().shape.kind;
  return e;
}

}  // namespace slamm::planning
