// An analytic table-top scene - a floor plane and spheres standing on it - with its exact
// signed distance and ray depths, and the TSDF a perfect fusion of it would leave, for the
// ray-casting and tracking tests.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <random>
#include <vector>

#include "host/core/pose.h"
#include "host/core/tsdf_grid.h"

namespace slamm::test {

// World coordinates with the camera at the origin looking along +z, y down: the floor is the
// plane y = 0.3; signed distance is positive in free space.
struct Scene {
  struct Sphere {
    Eigen::Vector3d c;
    double r;
  };
  std::vector<Sphere> spheres;
  double sdf(const Eigen::Vector3d& p) const;
  // Camera-z depth of the first hit of a ray from the origin.
  std::optional<double> depth(const Eigen::Vector3d& ray) const;
};

// Three spheres of 8-18 cm radius, 0.9-1.4 m in front.
Scene random_scene(std::mt19937& rng);

// tsdf = clamp(sdf / mu) with mu = 4 voxels, observed wherever sdf > -mu; colours vary along x
// and z (a texture for the photometric term).
TsdfGrid analytic_grid(const Scene& scene, int n, double side, const Pose& world_from_volume);

}  // namespace slamm::test
