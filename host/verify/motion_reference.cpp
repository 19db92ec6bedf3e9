#include "host/verify/motion_reference.h"

#include <algorithm>
#include <cmath>

namespace slamm {

Image<std::uint32_t> motion_codes_reference(const MotionInputs& in, const gpu::MotionPush& push) {
  const int w = static_cast<int>(push.size.x), h = static_cast<int>(push.size.y);
  Image<std::uint32_t> codes(w, h, SLAMM_MOTION_NONE);
  for (std::size_t i = 0; i < codes.pixels.size(); ++i) {
    if ((push.flags & SLAMM_MOTION_EXCLUDE) != 0u && in.exclude->pixels[i] != 0u) continue;
    const float dv = in.virtual_depth->pixels[i];
    const float dl = in.live_depth->pixels[i];
    if (!(dv > 0.0f) || !(dl > 0.0f)) continue;
    const float threshold = std::max(push.min_depth_diff, push.noise_z2 * dl * dl);
    const float diff = dv - dl;
    if (diff > threshold) {
      codes.pixels[i] = SLAMM_MOTION_NEARER;
    } else if (-diff > threshold) {
      codes.pixels[i] = SLAMM_MOTION_FARTHER;
    } else if (push.intensity_diff > 0.0f &&
               std::abs(in.virtual_intensity->pixels[i] - in.live_intensity->pixels[i]) > push.intensity_diff) {
      codes.pixels[i] = SLAMM_MOTION_APPEARANCE;
    }
  }
  return codes;
}

}  // namespace slamm
