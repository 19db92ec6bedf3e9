// A TSDF grid holding an analytic sphere under a random volume pose, with a linear colour
// ramp: the input of the marching-cubes and mesh-file tests.
#pragma once

#include <Eigen/Core>
#include <glm/vec4.hpp>

#include <cstdint>
#include <random>

#include "host/core/pose.h"
#include "host/core/tsdf_grid.h"

namespace slamm::test {

// A random rigid pose (twist components uniform in [-2, 2]).
Pose random_pose(std::mt19937& rng);

// Voxel colour as a linear function of the position in the volume (one ramp per channel), so
// that a correctly interpolated vertex colour equals the ramp at the vertex.
glm::dvec4 colour_ramp(const Eigen::Vector3d& p_volume, double side);

// RGBA8 of a colour in 0-255 per channel, rounded and clamped.
std::uint32_t pack_rgba(const glm::dvec4& c);

struct Sphere {
  TsdfGrid grid;
  Eigen::Vector3d centre_world;
  double radius = 0;
};

// A 1 m volume holding a sphere of `radius` whose centre is randomly offset from the volume's
// centre, under a random volume pose: tsdf = clamp((|p - c| - r) / mu), the exact signed
// distance truncated at mu = 3 voxels, which is more than the longest cut edge, so every
// crossing is interpolated between unclamped values.
Sphere make_sphere(std::mt19937& rng, int n, double radius = 0.3);

}  // namespace slamm::test
