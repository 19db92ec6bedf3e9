// CPU reference of Gamma's per-pixel comparison (shaders/verify/motion_diff.comp), in the
// shader's float arithmetic and order, for the GPU test.
#pragma once

#include <cstdint>

#include "host/core/image.h"
#include "motion_push.h"

namespace slamm {

struct MotionInputs {
  const Image<float>* virtual_depth = nullptr;
  const Image<float>* virtual_intensity = nullptr;
  const Image<float>* live_depth = nullptr;
  const Image<float>* live_intensity = nullptr;
  const Image<std::uint32_t>* exclude = nullptr;  // read when push.flags has SLAMM_MOTION_EXCLUDE
};

// Motion codes (SLAMM_MOTION_*) of every pixel.
Image<std::uint32_t> motion_codes_reference(const MotionInputs& in, const gpu::MotionPush& push);

}  // namespace slamm
