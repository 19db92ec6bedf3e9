// Parameters of Gamma, motion verification (DESIGN.md section 5): the per-pixel thresholds of
// I_o = I_v - I_l and the cleaning and size rule for its contours.
#pragma once

#include "motion_push.h"

namespace slamm {

struct MotionParams {
  // A depth change is motion when it exceeds max(min_depth_diff, noise_z2 z^2): 1.5 cm at table
  // distance (DESIGN.md), growing with the Kinect's axial noise, about 3 sigma of
  // sigma(z) = 1.2 mm + 1.9 mm (z - 0.4)^2 (Nguyen et al. 2012) beyond 2.5 m.
  float min_depth_diff = 0.015f;
  float noise_z2 = 0.006f;
  // At equal depth an intensity change above this is motion (an object pushed along its own
  // footprint); 0 disables the appearance test (e.g. under changing light).
  float intensity_diff = 0.25f;
  // Morphological cleaning of the motion pixels: opening removes isolated pixels and one-pixel
  // seams along depth edges (where the model and the live frame disagree by sub-pixel shifts),
  // closing fills the holes that sensor dropouts leave inside a moved object.
  int open_radius = 2;
  int close_radius = 3;
  // d1: a motion region needs at least this many pixels to become a contour (paper eq. 8).
  int min_pixels = 300;
};

// The push constants for a w x h frame.
inline gpu::MotionPush motion_push(const MotionParams& params, int width, int height, bool exclude) {
  gpu::MotionPush push{};
  push.size = {static_cast<gpu::uint>(width), static_cast<gpu::uint>(height)};
  push.min_depth_diff = params.min_depth_diff;
  push.noise_z2 = params.noise_z2;
  push.intensity_diff = params.intensity_diff;
  push.flags = exclude ? SLAMM_MOTION_EXCLUDE : 0u;
  return push;
}

}  // namespace slamm
