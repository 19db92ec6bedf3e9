// Plain CPU reference of the level-set shaders (shaders/levelset/*.comp), in the same
// arithmetic order, for the GPU-vs-CPU tests. See levelset_evolve.comp for the equation.
#pragma once

#include <cstdint>
#include <glm/vec2.hpp>

#include "host/core/image.h"
#include "levelset_push.h"

namespace slamm::objects::reference {

// One iteration of L over push's window: the result equals phi outside the window and outside
// the domain (non-zero = inside). posteriors holds (P_f, P_b) per pixel.
Image<float> evolve_once(const Image<float>& phi, const Image<glm::vec2>& posteriors,
                         const Image<std::uint32_t>& domain, const gpu::LevelsetPush& push);

// H: 1 where phi <= 0, else 0 (NaN included).
Image<std::uint32_t> heaviside_mask(const Image<float>& phi);

}  // namespace slamm::objects::reference
