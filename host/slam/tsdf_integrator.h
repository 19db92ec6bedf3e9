// F: fuses one RGB-D frame into a TsdfVolume on the GPU (shaders/fusion/*.comp): depth tiles,
// brick culling, indirect dispatch over the kept bricks. Depth is the unfiltered metric depth
// (Preprocessor::raw_metres()); normals the live level-0 normal map (camera frame, w = 1 valid),
// which turns the projective distance into a distance along the surface normal; colour RGBA8; an optional mask (one uint per pixel, non-zero =
// may contribute) restricts fusion to an object's pixels.
#pragma once

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/kernel.h"
#include "engine/stream.h"
#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/slam/tsdf_view.h"
#include "host/slam/tsdf_volume.h"

namespace slamm {

// What a fusion mask means: `contribute`, non-zero pixels fuse; `heal` (S_0 after something
// moved), 1 fuses and 2 marks a changed pixel whose voxels forget what they held first.
enum class MaskUse { contribute, heal };

class TsdfIntegrator {
 public:
  // Sized for images of the given intrinsics.
  TsdfIntegrator(engine::Context& context, const Intrinsics& intrinsics);

  // Fuses images of a window of the camera from now on (see Preprocessor::set_window).
  void set_window(const Intrinsics& window);

  // Records fusion into `volume` (timing scopes "integrate_cull" and "integrate").
  void record(engine::Stream& stream, const TsdfVolume& volume, const engine::Buffer& depth,
              const engine::Buffer& normal, const engine::Buffer& rgba, const engine::Buffer* mask, const Pose& world_from_camera,
              ViewRange range = {}, MaskUse use = MaskUse::contribute) const;

 private:
  Intrinsics capacity_;
  Intrinsics intrinsics_;
  engine::Kernel tiles_;
  engine::Kernel cull_;
  engine::Kernel brick_dispatch_;
  engine::Kernel integrate_;
  engine::Buffer tile_buffer_;
  engine::Buffer frame_bounds_;  // depth_tiles.comp's least front and most reach
};

}  // namespace slamm
