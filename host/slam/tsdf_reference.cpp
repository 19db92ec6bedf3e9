#include "host/slam/tsdf_reference.h"

#include <glm/gtc/packing.hpp>
#include <glm/packing.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

namespace slamm::reference {
namespace {

// Storage precision of the GPU volume.
float as_half(float v) { return glm::unpackHalf1x16(glm::packHalf1x16(v)); }

}  // namespace

void integrate(TsdfGrid& grid, const Image<float>& depth, const Image<std::uint32_t>& rgba,
               const Image<std::uint32_t>* mask, const Intrinsics& k, const Pose& world_from_camera,
               const FusionSettings& settings) {
  const Pose camera_from_volume = world_from_camera.inverse() * grid.world_from_volume;
  const Eigen::Matrix<float, 3, 4> t = camera_from_volume.matrix().topRows<3>().cast<float>();
  const auto voxel = static_cast<float>(grid.voxel_size);
  const auto mu = static_cast<float>(grid.truncation);
  for (int z = 0; z < grid.n; ++z) {
    for (int y = 0; y < grid.n; ++y) {
      for (int x = 0; x < grid.n; ++x) {
        const Eigen::Vector4f pv((static_cast<float>(x) + 0.5f) * voxel, (static_cast<float>(y) + 0.5f) * voxel,
                                 (static_cast<float>(z) + 0.5f) * voxel, 1.0f);
        const Eigen::Vector3f pc = t * pv;
        if (pc.z() <= 0.0f) continue;
        const int px = static_cast<int>(std::floor(k.fx * pc.x() / pc.z() + k.cx + 0.5f));
        const int py = static_cast<int>(std::floor(k.fy * pc.y() / pc.z() + k.cy + 0.5f));
        if (px < 0 || py < 0 || px >= depth.width || py >= depth.height) continue;
        const float d = depth.at(px, py);
        if (d <= 0.0f) continue;
        if (mask && mask->at(px, py) == 0) continue;
        const float eta = d - pc.z();
        if (eta < -mu) continue;
        const std::size_t i = grid.index(x, y, z);
        const float w = grid.weight[i];
        const float f_old = w > 0 ? grid.tsdf[i] : 0.0f;
        const float f = std::min(1.0f, eta / mu);
        grid.tsdf[i] = as_half((f_old * w + f) / (w + 1.0f));
        grid.weight[i] = as_half(std::min(w + 1.0f, settings.max_weight));
        if (std::abs(eta) < mu) {
          const glm::vec4 old = glm::unpackUnorm4x8(grid.rgba[i]);
          const float cw = std::round(old.w * 255.0f);
          const glm::vec4 fresh = glm::unpackUnorm4x8(rgba.at(px, py));
          const glm::vec3 colour = (glm::vec3(old) * cw + glm::vec3(fresh)) / (cw + 1.0f);
          grid.rgba[i] = glm::packUnorm4x8(glm::vec4(colour, std::min(cw + 1.0f, 255.0f) / 255.0f));
        }
      }
    }
  }
}

}  // namespace slamm::reference
