// A learned object's box from its model: the mesh's bounds along the model volume's axes (the
// discovered box's), posed where the model was last tracked. Once an object was seen from more
// sides than discovery saw, and has moved, this is where it is and how big: report.json's
// extents and the grasp's target come from here.
#pragma once

#include <string>

#include <Eigen/Core>

#include "host/core/pose.h"
#include "host/mesh/mesh.h"
#include "host/objects/object_model.h"
#include "robot/planning/planning_scene.h"

namespace slamm {

struct ModelBox {
  Pose world_from_box = Pose::Identity();  // the box's centre, the model volume's axes
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();
};

// `mesh`: model.mesh() (in the model's frame), not empty; throws std::invalid_argument if it is.
ModelBox model_box(const objects::ObjectModel& model, const Mesh& mesh);

// The planner's estimate of the object the model learned, named `name`.
planning::ObjectEstimate model_estimate(const ModelBox& box, const std::string& name);

}  // namespace slamm
