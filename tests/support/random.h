// Fresh random test inputs. Each test gets a new seed (from std::random_device) that is
// printed with any failure, and SLAMM_TEST_SEED=<n> replays one.
#pragma once

#include <glm/vec4.hpp>

#include <cstdint>
#include <random>

#include "host/core/image.h"
#include "tests/support/seed.h"

namespace slamm::test {

// Raw uint16 depth of a random piecewise-planar scene in millimetres: Voronoi cells, each a
// random slanted plane 0.4-5 m away, with 2 mm noise, 4 % holes and a few out-of-range values.
Image<std::uint16_t> random_depth_mm(std::mt19937& rng, int width, int height);
// Metric depth of the same kind (after depth_to_metres with the default parameters).
Image<float> random_depth_m(std::mt19937& rng, int width, int height);
// Random unit normals (w = 1) facing a camera looking along +z, a fifth of them invalid (w = 0).
Image<glm::vec4> random_normals(std::mt19937& rng, int width, int height);
// Uniform random RGBA8.
Image<std::uint32_t> random_rgba(std::mt19937& rng, int width, int height);

}  // namespace slamm::test
