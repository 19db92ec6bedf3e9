// Geometry of the scene's convex primitives, independent of any physics engine: volumes (to
// share an object's mass among its parts), support points (lowest point, footprint) and an
// exact intersection test (GJK), so that a scene is validated before anything is simulated.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "robot/sim/scene.h"

namespace slamm::sim {

double volume(const Shape& shape);

// The point of the shape, placed at T_world_shape, farthest along `direction` (need not be
// unit). Every primitive here is convex, so support points describe it completely.
Eigen::Vector3d support_point(const Shape& shape, const Pose& T_world_shape,
                              const Eigen::Vector3d& direction);

// Lowest z of an object's parts when its frame is at T_world_object.
double lowest_z(const SceneObject& object, const Pose& T_world_object);

// True when the two placed shapes overlap by more than about `tolerance` metres (touching is
// fine). Boolean GJK on the Minkowski difference, each shape first shrunk by tolerance/2: a
// box's faces move in by that much, so across its edges and corners the allowance grows to at
// most 1.4 x tolerance.
bool shapes_intersect(const Shape& a, const Pose& T_world_a, const Shape& b, const Pose& T_world_b,
                      double tolerance = 1e-4);

// The static boxes a table is made of: the top slab first, then four legs reaching the floor.
// Physics and rendering both use this, so what is drawn is what collides.
struct PlacedBox {
  Eigen::Vector3d extents;  // full edge lengths
  Pose T_world_box;         // box centre
};
std::vector<PlacedBox> table_boxes(const Table& table);

}  // namespace slamm::sim
