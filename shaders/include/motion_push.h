// Push constants of Gamma's per-pixel comparison (shaders/verify/motion_diff.comp) and the
// motion codes it writes; the CPU reference (host/verify/motion_reference.cpp) uses the same.
#ifndef SLAMM_MOTION_PUSH_H
#define SLAMM_MOTION_PUSH_H

#include "slamm_shared.h"

SLAMM_GPU_BEGIN

// Per-pixel verdict of I_o = I_v - I_l.
#define SLAMM_MOTION_NONE 0u      // no change, or not comparable (either depth missing, masked)
#define SLAMM_MOTION_NEARER 1u    // the live surface lies in front of the model: something arrived
#define SLAMM_MOTION_FARTHER 2u   // the live surface lies behind the model: something left
#define SLAMM_MOTION_APPEARANCE 3u  // same depth, different intensity: something slid in place

// Push flag: binding 4 holds an exclusion mask (the robot's links); nonzero pixels are never motion.
#define SLAMM_MOTION_EXCLUDE 1u

struct MotionPush {
  uvec2 size;            // width, height of every map
  float min_depth_diff;  // metres: a depth change below this is never motion
  float noise_z2;        // metres per metre^2: the threshold grows as noise_z2 * z^2 (Kinect axial noise)
  float intensity_diff;  // intensity change in [0, 1] that counts at equal depth; 0 disables it
  uint flags;            // SLAMM_MOTION_EXCLUDE
};
SLAMM_CHECK_OFFSET(MotionPush, size, 0);
SLAMM_CHECK_OFFSET(MotionPush, min_depth_diff, 8);
SLAMM_CHECK_OFFSET(MotionPush, noise_z2, 12);
SLAMM_CHECK_OFFSET(MotionPush, intensity_diff, 16);
SLAMM_CHECK_OFFSET(MotionPush, flags, 20);
SLAMM_CHECK_SIZE(MotionPush, 24);

SLAMM_GPU_END

#endif  // SLAMM_MOTION_PUSH_H
