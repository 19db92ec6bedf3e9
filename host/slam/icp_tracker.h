// E: frame-to-model ICP+RGB tracking over a 3-level pyramid (coarse to fine), reductions on
// the GPU (shaders/tracking/icp_reduce.comp), 6x6 Gauss-Newton solves on the host. It reports
// failure - too few inliers, an ill-conditioned system, an implausible jump - instead of a pose.
#pragma once

#include <array>
#include <string>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/kernel.h"
#include "engine/stream.h"
#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/slam/icp_params.h"
#include "host/slam/icp_system.h"

namespace slamm {

// Camera-frame maps of one pyramid level: vec4 vertices and normals (w = 1 valid), float
// intensity. The live frame's come from the Preprocessor, the reference's from ray casts.
struct TrackingLevel {
  const engine::Buffer* vertex = nullptr;
  const engine::Buffer* normal = nullptr;
  const engine::Buffer* intensity = nullptr;
  Intrinsics intrinsics;
};
using TrackingPyramid = std::array<TrackingLevel, 3>;

struct TrackResult {
  bool ok = false;
  Pose world_from_live = Pose::Identity();  // the estimate (the guess when !ok)
  std::string failure;                      // why not ok
  // Of the finest level that ran (level 0 unless its iterations are 0, see IcpParams):
  double inlier_ratio = 0;                  // inliers / pixels
  double inliers = 0;
  double rms_error = 0;                     // scaled residuals, last iteration
  int finest_level = 0;
  int iterations = 0;                       // reductions, all levels
  std::array<int, 3> level_iterations{};    // reductions per level, fine (0) to coarse (2)
  double gpu_ms = 0;                        // device time of the reductions
};

class IcpTracker {
 public:
  IcpTracker(engine::Context& context, const Intrinsics& level0, const IcpParams& params = {});

  // `coarsest_level` (2: the whole pyramid): from a guess known to be close the coarse levels
  // add nothing, and a small object's few pixels there fall under min_inliers.
  TrackResult track(engine::Stream& stream, const TrackingPyramid& live, const TrackingPyramid& reference,
                    const Pose& world_from_reference, const Pose& guess_world_from_live, int coarsest_level = 2) const;

  // One reduction at `level` for the estimate ref_from_live (the tests compare it with the CPU).
  IcpSystem reduce(engine::Stream& stream, const TrackingLevel& live, const TrackingLevel& reference, int level,
                   const Pose& ref_from_live, double* gpu_ms = nullptr) const {
    return reduce(stream, live, reference, level, ref_from_live, gpu_ms, true);
  }

  const IcpParams& params() const noexcept { return params_; }

 private:
  // With `mark`, first records the reference's marked intensity (icp_mark_reference.comp) into
  // marked_, which the reduction reads; a track marks once per level, before its iterations.
  IcpSystem reduce(engine::Stream& stream, const TrackingLevel& live, const TrackingLevel& reference, int level,
                   const Pose& ref_from_live, double* gpu_ms, bool mark) const;

  IcpParams params_;
  engine::Kernel mark_;
  engine::Kernel kernel_;
  engine::Buffer partials_;
  engine::Buffer marked_;  // level 0's pixels of floats, reused by each level in turn
  engine::Buffer readback_;
};

}  // namespace slamm
