// Signed distances to the scene's primitives (negative inside): the ground truth that learned
// object models are measured against (the mean distance of a model's mesh vertices to the true
// surface, issue 6).
#pragma once

#include <Eigen/Core>

#include "robot/sim/scene.h"

namespace slamm::sim {

// Exact signed distance from `p` (the shape's own frame) to the shape's surface.
double signed_distance(const Shape& shape, const Eigen::Vector3d& p);

// Signed distance from a world point to an object (the union of its parts) whose frame is at
// T_world_object: the minimum over the parts, exact outside the object; inside, where parts
// overlap, it may overstate the depth below the union's surface, never the sign.
double signed_distance(const SceneObject& object, const Pose& T_world_object, const Eigen::Vector3d& p_world);

}  // namespace slamm::sim
