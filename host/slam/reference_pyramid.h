// The model as E sees it: the ray cast of the model at one level (0, full resolution, unless
// E skips the fine levels), and the coarser levels built from that cast by the live frame's own
// kernels (2x2 block pyramid of depth and intensity, vertex and normal maps from depth) instead
// of more ray casts. Marching rays dominates a ray cast's cost, so levels 1 and 2 cast directly
// cost about a third of level 0 again; built from level 0 they cost a few milliseconds, and the
// coarse levels compare like with like with the live pyramid, which is made the same way. When
// E does not iterate at level 0 (the scene, SceneSlamConfig) the cast is made at level 1: a
// quarter of the rays.
#pragma once

#include <vector>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/stream.h"
#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/slam/icp_tracker.h"
#include "host/slam/preprocess_kernels.h"
#include "host/slam/preprocess_params.h"
#include "host/slam/raycaster.h"
#include "host/slam/tsdf_volume.h"

namespace slamm {

class ReferencePyramid {
 public:
  // params: the live frame's preprocess parameters (levels, depth jump, normal rules).
  ReferencePyramid(engine::Context& context, const Intrinsics& level0, const PreprocessParams& params);

  // Casts the volume from world_from_camera at `cast_level` and derives the coarser levels.
  void record(engine::Stream& stream, const Raycaster& raycaster, const TsdfVolume& volume,
              const Pose& world_from_camera, ViewRange range = {}, int cast_level = 0);

  // Casts into a window of the camera from now on (see Preprocessor::set_window).
  void set_window(const Intrinsics& window);

  // The levels of the last record(); those finer than its cast level have no maps (null).
  TrackingPyramid tracking() const;
  int cast_level() const noexcept { return cast_level_; }
  // Level 0, the full-resolution virtual view (depth, colour, Phong gray for figures): the last
  // cast when cast_level() is 0, else an older one.
  const RaycastMaps& level0() const noexcept { return casts_[0]; }

 private:
  struct Level {
    Intrinsics intrinsics;
    engine::Buffer depth, intensity, vertex, normal;
  };
  PreprocessParams params_;
  PreprocessKernels kernels_;
  engine::Context& context_;
  Intrinsics capacity_;
  Intrinsics window_;
  std::vector<RaycastMaps> casts_;  // per level; levels above 0 are made when first cast at
  std::vector<Level> derived_;      // levels 1 .. params.levels - 1, derived from the one above
  int cast_level_ = 0;
};

}  // namespace slamm
