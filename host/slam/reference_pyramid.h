// The model as E sees it: the ray cast of the model at level 0, and coarse levels built from
// that cast by the live frame's own kernels (2x2 block pyramid of depth and intensity, vertex
// and normal maps from depth) instead of two more ray casts. Marching rays dominates a ray
// cast's cost, so levels 1 and 2 cast directly cost about a third of level 0 again; built from
// level 0 they cost a few milliseconds, and the coarse levels compare like with like with the
// live pyramid, which is made the same way.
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

  // Casts the volume from world_from_camera at level 0 and derives the coarse levels.
  void record(engine::Stream& stream, const Raycaster& raycaster, const TsdfVolume& volume,
              const Pose& world_from_camera, ViewRange range = {}) const;

  // Casts into a window of the camera from now on (see Preprocessor::set_window).
  void set_window(const Intrinsics& window);

  TrackingPyramid tracking() const;
  // Level 0, the full-resolution virtual view (depth, colour, Phong gray for figures).
  const RaycastMaps& level0() const noexcept { return cast_; }

 private:
  struct Level {
    Intrinsics intrinsics;
    engine::Buffer depth, intensity, vertex, normal;
  };
  PreprocessParams params_;
  PreprocessKernels kernels_;
  Intrinsics capacity_;
  RaycastMaps cast_;
  std::vector<Level> coarse_;  // levels 1 .. params.levels - 1
};

}  // namespace slamm
