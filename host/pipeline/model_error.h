// How far a learned model is from the object's true shape (issue 6's measure): the mean and the
// 90th percentile of the distance of its mesh's vertices to the true surface, the mesh placed
// in the simulator's world. Evaluation only: it reads the simulator's ground truth.
#pragma once

#include <optional>

#include "host/core/pose.h"
#include "host/mesh/mesh.h"
#include "robot/sim/scene.h"

namespace slamm {

struct SurfaceError {
  double mean_mm = 0;
  double p90_mm = 0;
  std::size_t vertices = 0;
};

// `sim_from_mesh` takes the mesh's coordinates into the simulator's world; T_world_object is
// the object's true pose there. nullopt for an empty mesh.
std::optional<SurfaceError> surface_error(const Mesh& mesh, const Pose& sim_from_mesh, const sim::SceneObject& object,
                                          const Pose& T_world_object);

}  // namespace slamm
