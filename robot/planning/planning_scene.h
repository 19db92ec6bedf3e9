// What the planner avoids, in the robot's base frame: the table (its top and legs), the floor
// and the objects, each a named obstacle made of convex parts. Built either from the simulated
// scene description (exact shapes) or from perception (each object a box of its estimated
// extents, or the primitive of its shape kind when known); the target object is not part of
// it - the planner adds it itself, because it may touch the fingers at the contact stage.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robot/kinematics/workspace.h"
#include "robot/planning/convex.h"
#include "robot/sim/scene.h"

namespace slamm::planning {

struct Obstacle {
  enum class Kind { table, floor, object };
  std::string name;
  Kind kind = Kind::object;
  std::vector<Convex> parts;  // base frame
};

// An object as perception reports it: the pose of its bounding box's centre (box axes) and
// the box's full edge lengths, plus its primitive kind if known (round kinds stand along the
// box's z axis).
struct ObjectEstimate {
  std::string name;
  Eigen::Isometry3d T_world_object = Eigen::Isometry3d::Identity();
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();
  std::optional<sim::ShapeKind> kind;
};

// The table's top surface, for keeping pushed objects on it.
struct TableTop {
  Eigen::Isometry3d T_base_top = Eigen::Isometry3d::Identity();  // centre of the top, z up
  Eigen::Vector2d size = Eigen::Vector2d::Zero();
};

struct PlanningScene {
  Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
  TableTop table;
  std::vector<Obstacle> obstacles;
  // The objects' footprints for the poke direction: what is near the target on the table.
  std::vector<ObjectEstimate> objects;
  // Where the end effector may go: the table's workspace, the same one the safety layer of
  // the hardware interface checks (sim::table_workspace), so that every plan is executable.
  // Empty box (a scene built by hand): unbounded.
  robot::Workspace workspace;
};

// A scene primitive at T_base_shape as a convex (the same solid: capsule caps included).
Convex convex_from_shape(const sim::Shape& shape, const Eigen::Isometry3d& T_base_shape);

// The simulated scene: table boxes, a floor slab, every object's exact parts except the one
// named `target` (empty: keep all).
PlanningScene planning_scene_from(const sim::Scene& scene, std::string_view target = {});

// A scene from perception: the table and a list of object estimates (T_world_base: where the
// robot's base is in the world).
PlanningScene planning_scene_from(const Eigen::Isometry3d& T_world_base, const sim::Table& table,
                                  const std::vector<ObjectEstimate>& objects);

// The collision geometry of an estimate, in the base frame: a box of its extents, or the
// round primitive of its kind that fills the box (a cylinder of diameter max(x, y), ...).
Obstacle obstacle_from_estimate(const ObjectEstimate& estimate,
                                const Eigen::Isometry3d& T_base_world);

// The bounding box of a scene object in its own frame, as an estimate (what a perfect
// perception would report); kind is the part's kind for a one-part object in its own axes.
ObjectEstimate estimate_from_object(const sim::SceneObject& object);

}  // namespace slamm::planning
