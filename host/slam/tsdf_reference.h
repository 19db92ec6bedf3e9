// CPU references of the TSDF shaders, written to the same definitions (shaders/fusion,
// shaders/raycast) and the same storage precision (half-float tsdf and weight, 8-bit colour).
#pragma once

#include <glm/vec4.hpp>

#include <cstdint>

#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/core/tsdf_grid.h"

namespace slamm::reference {

struct FusionSettings {
  float max_weight = 100.0f;
  // Healing (integrate.comp, flags bit 1): where the mask is 2, voxels forget what they held.
  bool heal = false;
  // TsdfVolumeConfig::fuse_all_free_space: free space fused in every brick.
  bool all_free_space = false;
};

// F over every voxel (no culling: the reference shows what culling must not change). Free
// space is fused only in bricks that held a surface before the frame, as integrate.comp does,
// unless settings.all_free_space.
void integrate(TsdfGrid& grid, const Image<float>& depth, const Image<glm::vec4>& normal,
               const Image<std::uint32_t>& rgba,
               const Image<std::uint32_t>* mask, const Intrinsics& k, const Pose& world_from_camera,
               const FusionSettings& settings = {});

// Upsilon: ray casting into a virtual camera, as shaders/raycast/raycast.comp.
struct RaycastResult {
  Image<float> depth;
  Image<glm::vec4> vertex, normal;
  Image<std::uint32_t> rgba;
  Image<float> intensity, gray;
};
RaycastResult raycast(const TsdfGrid& grid, const Intrinsics& k, const Pose& world_from_camera,
                      float near_plane = 0.1f, float far_plane = 8.0f);

}  // namespace slamm::reference
