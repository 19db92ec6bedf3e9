// Push constants of every preprocess shader (shaders/preprocess/*.comp). One struct for the
// whole stage: each kernel reads the fields it needs.
#ifndef SLAMM_PREPROCESS_PUSH_H
#define SLAMM_PREPROCESS_PUSH_H

#include "slamm_shared.h"

SLAMM_GPU_BEGIN

struct PreprocessPush {
  vec4 intrinsics;          // fx, fy, cx, cy of the output level, in pixels
  uvec2 size;               // output width, height
  uvec2 input_size;         // input width, height (the finer level for the pyramid)
  float depth_scale;        // metres per raw depth unit (0.001 for millimetres)
  float min_depth;          // metres; nearer readings are invalid (0)
  float max_depth;          // metres; farther readings are invalid (0)
  float sigma_space;        // bilateral spatial sigma, pixels
  float sigma_range;        // bilateral range sigma, metres
  float depth_jump;         // metres: pyramid children farther than this from the nearest are dropped
  float normal_jump_ratio;  // a neighbour whose depth differs by more than ratio*depth breaks a normal
};
SLAMM_CHECK_OFFSET(PreprocessPush, intrinsics, 0);
SLAMM_CHECK_OFFSET(PreprocessPush, size, 16);
SLAMM_CHECK_OFFSET(PreprocessPush, input_size, 24);
SLAMM_CHECK_OFFSET(PreprocessPush, depth_scale, 32);
SLAMM_CHECK_OFFSET(PreprocessPush, min_depth, 36);
SLAMM_CHECK_OFFSET(PreprocessPush, max_depth, 40);
SLAMM_CHECK_OFFSET(PreprocessPush, sigma_space, 44);
SLAMM_CHECK_OFFSET(PreprocessPush, sigma_range, 48);
SLAMM_CHECK_OFFSET(PreprocessPush, depth_jump, 52);
SLAMM_CHECK_OFFSET(PreprocessPush, normal_jump_ratio, 56);
SLAMM_CHECK_SIZE(PreprocessPush, 60);

// Pixels along x that one invocation of the bilateral filter writes (shaders/preprocess/bilateral.comp).
#define SLAMM_BILATERAL_RUN 4u

SLAMM_GPU_END

#endif  // SLAMM_PREPROCESS_PUSH_H
