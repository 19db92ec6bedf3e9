#include "host/slam/tsdf_volume.h"

#include <fmt/format.h>
#include <glm/gtc/packing.hpp>
#include <glm/packing.hpp>

#include <cmath>
#include <stdexcept>

#include "engine/error.h"
#include "engine/texel_view.h"
#include "engine/transfer.h"

namespace slamm {
namespace {

std::uint64_t voxel_bytes(int n) {
  const auto s = static_cast<std::uint64_t>(n);
  return s * s * s * 8;
}

engine::Buffer make_voxels(engine::Context& context, const TsdfVolumeConfig& config) {
  validate(config);
  const auto bytes = voxel_bytes(config.resolution);
  const auto& info = context.info();
  if (!info.buffer_device_address) {
    throw engine::UnsupportedError(fmt::format("{}: TSDF volumes need bufferDeviceAddress", info.name));
  }
  // Fusion and ray casting read each of the volume's two word arrays through one texel view.
  const auto side = static_cast<std::uint64_t>(config.resolution);
  const std::uint64_t voxels = side * side * side;
  if (voxels > info.max_texel_buffer_elements) {
    throw engine::UnsupportedError(fmt::format(
        "a {}^3 TSDF volume has {} voxels, more than {} reads through one texel view ({}, "
        "maxTexelBufferElements); lower --resolution",
        config.resolution, voxels, info.name, info.max_texel_buffer_elements));
  }
  std::uint64_t device_memory = 0;
  for (const auto& h : info.heaps) device_memory = std::max(device_memory, h.device_local ? h.size : 0);
  if (bytes > device_memory / 2) {
    throw engine::UnsupportedError(fmt::format(
        "a {}^3 TSDF volume needs {} MiB, more than half of {}'s {} MiB of device memory; lower --resolution",
        config.resolution, bytes >> 20, info.name, device_memory >> 20));
  }
  return engine::Buffer(context, bytes, engine::MemoryIntent::DeviceLocal, fmt::format("tsdf {}^3", config.resolution));
}

}  // namespace

void validate(const TsdfVolumeConfig& c) {
  if (c.resolution < 8 || c.resolution % 8 != 0 || c.resolution > 1024) {
    throw std::invalid_argument(fmt::format("TSDF resolution {}: must be a multiple of 8 in [8, 1024]", c.resolution));
  }
  if (!std::isfinite(c.side) || c.side <= 0) {
    throw std::invalid_argument(fmt::format("TSDF volume side {} m: must be positive", c.side));
  }
  if (!c.world_from_volume.matrix().allFinite()) throw std::invalid_argument("TSDF volume pose is not finite");
  if (!(c.truncation_voxels >= 1.0) || !(c.max_weight >= 1.0f) || c.max_weight > 2048.0f) {
    throw std::invalid_argument("TSDF truncation must be >= 1 voxel and max weight in [1, 2048]");
  }
}

std::size_t voxel_index(int x, int y, int z, int n) {
  const auto bricks = static_cast<std::size_t>(n / 8);
  const auto bx = static_cast<std::size_t>(x / 8), by = static_cast<std::size_t>(y / 8),
             bz = static_cast<std::size_t>(z / 8);
  const auto lx = static_cast<std::size_t>(x % 8), ly = static_cast<std::size_t>(y % 8),
             lz = static_cast<std::size_t>(z % 8);
  return ((bz * bricks + by) * bricks + bx) * 512 + (lz * 8 + ly) * 8 + lx;
}

TsdfVolume::TsdfVolume(engine::Context& context, const TsdfVolumeConfig& config)
    : config_(config),
      voxels_(make_voxels(context, config)),
      brick_list_(context, (static_cast<std::uint64_t>(bricks()) + 4) * 4, engine::MemoryIntent::DeviceLocal,
                  "tsdf brick list"),
      brick_flags_(context, (static_cast<std::uint64_t>(bricks()) + regions()) * 4, engine::MemoryIntent::DeviceLocal,
                   "tsdf brick flags") {
  const auto n = static_cast<VkDeviceSize>(config_.resolution);
  const VkDeviceSize words = n * n * n;
  tsdf_words_ = &voxels_.texels(VK_FORMAT_R32_UINT, 0, words);
  colour_words_ = &voxels_.texels(VK_FORMAT_R32_UINT, words, words);
}

void TsdfVolume::clear(engine::Stream& stream) const {
  stream.fill(voxels_, 0u);
  stream.fill(brick_flags_, 0u);
}

std::vector<std::uint32_t> brick_flags(const TsdfGrid& grid) {
  const int b = grid.n / 8;
  std::vector<std::uint32_t> flags(static_cast<std::size_t>(b) * static_cast<std::size_t>(b) * static_cast<std::size_t>(b), 0u);
  for (int z = 0; z < grid.n; ++z) {
    for (int y = 0; y < grid.n; ++y) {
      for (int x = 0; x < grid.n; ++x) {
        const std::size_t i = grid.index(x, y, z);
        if (grid.weight[i] > 0 && grid.tsdf[i] < 1.0f) {
          flags[(static_cast<std::size_t>(z / 8) * static_cast<std::size_t>(b) + static_cast<std::size_t>(y / 8)) *
                    static_cast<std::size_t>(b) +
                static_cast<std::size_t>(x / 8)] = 1u;
        }
      }
    }
  }
  const int r = (b + SLAMM_REGION_BRICKS - 1) / SLAMM_REGION_BRICKS;
  const std::size_t brick_count = flags.size();
  flags.resize(brick_count + TsdfVolume::region_count(grid.n), 0u);
  for (int z = 0; z < b; ++z) {
    for (int y = 0; y < b; ++y) {
      for (int x = 0; x < b; ++x) {
        if (flags[(static_cast<std::size_t>(z) * static_cast<std::size_t>(b) + static_cast<std::size_t>(y)) *
                      static_cast<std::size_t>(b) + static_cast<std::size_t>(x)] == 0u) continue;
        const int rx = x / SLAMM_REGION_BRICKS, ry = y / SLAMM_REGION_BRICKS, rz = z / SLAMM_REGION_BRICKS;
        flags[brick_count + static_cast<std::size_t>((rz * r + ry) * r + rx)] = 1u;
      }
    }
  }
  return flags;
}

TsdfGrid TsdfVolume::download(engine::Context& context) const {
  const int n = config_.resolution;
  TsdfGrid grid(n, voxel_size(), truncation());
  grid.world_from_volume = config_.world_from_volume;
  // The tsdf words, then the colour words (tsdf_voxel.glsl).
  const auto raw = engine::download<std::uint32_t>(context, voxels_, 2 * grid.count());
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const std::size_t at = voxel_index(x, y, z, n);
        const glm::uvec2 v(raw[at], raw[grid.count() + at]);
        const glm::vec2 fw = glm::unpackHalf2x16(v.x);
        const std::size_t i = grid.index(x, y, z);
        grid.weight[i] = fw.y;
        grid.tsdf[i] = fw.y > 0 ? fw.x : 1.0f;
        grid.rgba[i] = v.y;
      }
    }
  }
  return grid;
}

void TsdfVolume::upload(engine::Context& context, const TsdfGrid& grid) const {
  const int n = config_.resolution;
  if (grid.n != n) throw std::invalid_argument(fmt::format("grid of {}^3 into a volume of {}^3", grid.n, n));
  std::vector<std::uint32_t> raw(2 * grid.count(), 0u);
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const std::size_t i = grid.index(x, y, z);
        if (grid.weight[i] <= 0) continue;
        const std::size_t at = voxel_index(x, y, z, n);
        raw[at] = glm::packHalf2x16({grid.tsdf[i], grid.weight[i]});
        raw[grid.count() + at] = grid.rgba[i];
      }
    }
  }
  engine::upload<std::uint32_t>(context, voxels_, raw);
  const auto flags = slamm::brick_flags(grid);
  engine::upload<std::uint32_t>(context, brick_flags_, flags);
}

std::uint32_t TsdfVolume::kept_bricks(engine::Context& context) const {
  return engine::download<std::uint32_t>(context, brick_list_, 1)[0];
}

}  // namespace slamm
