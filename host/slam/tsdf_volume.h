// A TSDF volume on the device: n^3 voxels of 8 bytes (see shaders/include/tsdf_voxel.glsl for
// the layout), placed in the world by a pose and a side length, plus the brick list that
// fusion's culling fills. The same class serves the scene S_0 and every object S_i.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/stream.h"
#include "host/core/pose.h"
#include "host/core/tsdf_grid.h"
#include "tsdf_push.h"

namespace slamm {

struct TsdfVolumeConfig {
  int resolution = 256;                    // n voxels per side: a multiple of 8
  double side = 2.0;                       // metres
  Pose world_from_volume = Pose::Identity();  // the volume's corner (voxel 0's outer corner)
  double truncation_voxels = 5.0;          // mu in voxels (DESIGN: 4-6)
  float max_weight = 100.0f;               // W_max
  // Fuse free space in every brick (KinectFusion) rather than only in bricks that hold a
  // surface (the default; see shaders/fusion/integrate.comp).
  bool fuse_all_free_space = false;
};

// Throws std::invalid_argument naming the bad field.
void validate(const TsdfVolumeConfig& config);

class TsdfVolume {
 public:
  // Throws UnsupportedError when the volume does not fit the device.
  TsdfVolume(engine::Context& context, const TsdfVolumeConfig& config);

  const TsdfVolumeConfig& config() const noexcept { return config_; }
  int resolution() const noexcept { return config_.resolution; }
  double voxel_size() const noexcept { return config_.side / config_.resolution; }
  double truncation() const noexcept { return config_.truncation_voxels * voxel_size(); }
  std::uint32_t bricks() const noexcept {
    const auto b = static_cast<std::uint32_t>(config_.resolution / 8);
    return b * b * b;
  }
  // Regions of SLAMM_REGION_BRICKS^3 bricks (the last ones per side may be partial).
  std::uint32_t regions() const noexcept { return region_count(config_.resolution); }
  static std::uint32_t region_count(int resolution) noexcept {
    const auto r = static_cast<std::uint32_t>((resolution / 8 + SLAMM_REGION_BRICKS - 1) / SLAMM_REGION_BRICKS);
    return r * r * r;
  }
  const engine::Buffer& voxels() const noexcept { return voxels_; }
  // The voxels' tsdf words and colour words (tsdf_voxel.glsl) as texel buffers, for kernels
  // that read them (a texel load is cheaper than a device-address load on lavapipe).
  const engine::TexelView& tsdf_words() const noexcept { return *tsdf_words_; }
  const engine::TexelView& colour_words() const noexcept { return *colour_words_; }
  const engine::Buffer& brick_list() const noexcept { return brick_list_; }
  // One uint per brick: 1 when it holds a surface (an observed voxel with tsdf < 1). Fusion
  // keeps it up to date for the bricks it touches; ray casting skips bricks at 0. Then one uint
  // per region (x fastest): 1 when one of its bricks has held a surface since the last clear
  // or upload - conservative, as fusion sets region flags but never clears them (a surface
  // rarely leaves; when one does, the region's empty bricks are still leapt one by one).
  const engine::Buffer& brick_flags() const noexcept { return brick_flags_; }

  // Every voxel back to "never observed".
  void clear(engine::Stream& stream) const;
  // Blocking copies for export, tests and tools.
  TsdfGrid download(engine::Context& context) const;
  void upload(engine::Context& context, const TsdfGrid& grid) const;
  // The number of bricks the last fusion kept (blocking; for tests and statistics).
  std::uint32_t kept_bricks(engine::Context& context) const;

 private:
  TsdfVolumeConfig config_;
  engine::Buffer voxels_;
  const engine::TexelView* tsdf_words_ = nullptr;    // views kept by voxels_
  const engine::TexelView* colour_words_ = nullptr;
  engine::Buffer brick_list_;  // [count, gx, gy, gz, brick ids...]
  engine::Buffer brick_flags_;
};

// Brick-major voxel index (mirrors voxel_index() in tsdf_voxel.glsl).
std::size_t voxel_index(int x, int y, int z, int n);

// Per brick (x fastest), whether it holds an observed voxel with tsdf < 1 (as the GPU keeps it),
// followed by one flag per region: whether any of its bricks does.
std::vector<std::uint32_t> brick_flags(const TsdfGrid& grid);

}  // namespace slamm
