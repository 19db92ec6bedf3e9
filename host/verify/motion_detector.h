// Gamma on the GPU, the per-pixel half (shaders/verify/motion_diff.comp): the model's virtual
// image at the live pose against the live frame, into a map of motion codes (motion_push.h).
// The contours are extracted on the host (motion_contours.h) from the read-back codes.
#pragma once

#include <cstdint>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/kernel.h"
#include "engine/stream.h"
#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/slam/raycaster.h"
#include "host/verify/motion_params.h"

namespace slamm {

class MotionDetector {
 public:
  MotionDetector(engine::Context& context, const Intrinsics& intrinsics, const MotionParams& params = {});

  // Records the comparison (timing scope "motion") of the virtual view against the live
  // metric depth (unfiltered: the filter would smear an object's edge into the table) and
  // intensity, all at the detector's intrinsics. `exclude`, when given, is a uint per pixel;
  // nonzero pixels (the robot's links) are never motion.
  void record(engine::Stream& stream, const RaycastMaps& virtual_view, const engine::Buffer& live_depth,
              const engine::Buffer& live_intensity, const engine::Buffer* exclude = nullptr) const;

  // The codes of the last recorded comparison (after its submission completed).
  const engine::Buffer& codes() const noexcept { return codes_; }
  Image<std::uint32_t> read_back() const;

  const MotionParams& params() const noexcept { return params_; }
  const Intrinsics& intrinsics() const noexcept { return intrinsics_; }

 private:
  engine::Context* context_;
  Intrinsics intrinsics_;
  MotionParams params_;
  engine::Kernel kernel_;
  engine::Buffer codes_;
};

}  // namespace slamm
