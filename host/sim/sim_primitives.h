// A RenderWorld as the GPU structs of shaders/include/sim_render.h: the primitive buffer
// (intersected shapes first, then decals), the lights, and both passes' push constants.
#pragma once

#include <vector>

#include "host/core/intrinsics.h"
#include "host/sim/render_world.h"
#include "sim_render.h"

namespace slamm {

// sRGB [0, 1] -> linear light (IEC 61966-2-1): the scene's colours are sRGB, shading is linear.
float srgb_to_linear(float c);

std::vector<gpu::SimPrimitive> pack_primitives(const RenderWorld& world);
// Directional and point lights; ambient ones are summed by ambient_light().
std::vector<gpu::SimLight> pack_lights(const RenderWorld& world);
Eigen::Vector3f ambient_light(const RenderWorld& world);

gpu::SimRenderPush make_render_push(const RenderWorld& world, const Intrinsics& k,
                                    const sim::Pose& T_world_camera);
gpu::SimNoisePush make_noise_push(const sim::Camera& camera, std::uint64_t seed,
                                  std::uint32_t frame_index);

}  // namespace slamm
