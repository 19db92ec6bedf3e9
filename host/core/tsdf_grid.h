// A TSDF volume on the host: what the GPU volume downloads into and what marching cubes and
// the CPU references read. n^3 voxels of edge voxel_size; voxel (x, y, z) has its centre at
// world_from_volume * ((x + 0.5, y + 0.5, z + 0.5) * voxel_size). Index = (z * n + y) * n + x.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "host/core/pose.h"

namespace slamm {

struct TsdfGrid {
  int n = 0;
  double voxel_size = 0;                    // metres
  double truncation = 0;                    // metres (mu)
  Pose world_from_volume = Pose::Identity();
  std::vector<float> tsdf;                  // normalised to [-1, 1]; 1 = free or unknown
  std::vector<float> weight;                // 0 = never observed
  std::vector<std::uint32_t> rgba;          // RGBA8, R in the low byte

  TsdfGrid() = default;
  TsdfGrid(int n_, double voxel, double mu)
      : n(n_), voxel_size(voxel), truncation(mu),
        tsdf(count(), 1.0f), weight(count(), 0.0f), rgba(count(), 0u) {}

  std::size_t count() const noexcept {
    const auto s = static_cast<std::size_t>(n);
    return s * s * s;
  }
  std::size_t index(int x, int y, int z) const noexcept {
    const auto s = static_cast<std::size_t>(n);
    return (static_cast<std::size_t>(z) * s + static_cast<std::size_t>(y)) * s + static_cast<std::size_t>(x);
  }
  double side() const noexcept { return voxel_size * n; }
};

}  // namespace slamm
