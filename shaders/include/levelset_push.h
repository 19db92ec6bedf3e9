// Push constants of the level-set shaders (shaders/levelset/*.comp): one struct for L (one
// evolution step) and H (the foreground mask). Buffers are full images of `size`; a dispatch
// covers the window roi_origin .. roi_origin + roi_size (the tracking domain's box for L, the
// whole image for H).
#ifndef SLAMM_LEVELSET_PUSH_H
#define SLAMM_LEVELSET_PUSH_H

#include "slamm_shared.h"

SLAMM_GPU_BEGIN

struct LevelsetPush {
  uvec2 size;              // image width, height
  uvec2 roi_origin;        // first pixel of the dispatch window
  uvec2 roi_size;          // width, height of the dispatch window (inside the image)
  float time_step;         // dt of the explicit Euler step
  float epsilon;           // width of the smoothed Heaviside and delta, pixels
  float data_weight;       // weight of the pixel-wise posterior term
  float distance_weight;   // mu: DRLSE distance regularisation (keep |grad phi| near 1)
  float curvature_weight;  // nu: length penalty on the zero level set
  float min_gradient;      // floor of |grad phi| in the curvature term's 1/|grad phi|
};
SLAMM_CHECK_OFFSET(LevelsetPush, size, 0);
SLAMM_CHECK_OFFSET(LevelsetPush, roi_origin, 8);
SLAMM_CHECK_OFFSET(LevelsetPush, roi_size, 16);
SLAMM_CHECK_OFFSET(LevelsetPush, time_step, 24);
SLAMM_CHECK_OFFSET(LevelsetPush, epsilon, 28);
SLAMM_CHECK_OFFSET(LevelsetPush, data_weight, 32);
SLAMM_CHECK_OFFSET(LevelsetPush, distance_weight, 36);
SLAMM_CHECK_OFFSET(LevelsetPush, curvature_weight, 40);
SLAMM_CHECK_OFFSET(LevelsetPush, min_gradient, 44);
SLAMM_CHECK_SIZE(LevelsetPush, 48);

SLAMM_GPU_END

#endif  // SLAMM_LEVELSET_PUSH_H
