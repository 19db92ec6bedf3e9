// How far a learned model is from the object's true shape (issue 6's measure): the mean and the
// 90th percentile of the distance of its mesh's vertices to the true surface, the mesh placed
// in the simulator's world; and how much of the true surface the model has, side by side (a
// model seen from all sides, issue 6's "closed", covers every side). Evaluation only: it reads
// the simulator's ground truth.
#pragma once

#include <algorithm>
#include <array>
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

// The share of the object's true surface that has a mesh vertex within `radius`: the surface
// sampled on a grid of `spacing`, each sample judged by where its outward normal points in the
// simulator's world at T_world_object - four sides by the normal's azimuth (east: +x, north:
// +y, west, south), the top (normal within 45 degrees of up) and the bottom (within 45
// degrees of down). `all` leaves the bottom out, as nothing sees an object's underside while it
// stands on a table; only a grasped object held up to the camera can show it.
struct SurfaceCoverage {
  double all = 0;                   // of all samples but the bottom's
  std::array<double, 4> sides{};    // east, north, west, south
  double top = 0;
  double bottom = 0;
  double least_side() const { return *std::min_element(sides.begin(), sides.end()); }
};

SurfaceCoverage surface_coverage(const Mesh& mesh, const Pose& sim_from_mesh, const sim::SceneObject& object,
                                 const Pose& T_world_object, double radius = 0.003, double spacing = 0.0015);

}  // namespace slamm
