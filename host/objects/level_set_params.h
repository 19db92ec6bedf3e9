// The parameters of L (level-set evolution) and how they become the shaders' push constants.
// Defaults were tuned on the synthetic blob of the convergence test: a blob of radius about
// 40 px, grown from an off-centre circle half its size, settles at IoU 0.97-0.98 within 300
// iterations (what is left is mostly pixels of colours the initial histograms never saw).
// Re-initialising much more often than every 50 iterations stalls the front: each
// re-initialisation snaps the zero level to the pixel grid, undoing sub-pixel progress.
#pragma once

#include <opencv2/core/types.hpp>

#include "levelset_push.h"

namespace slamm::objects {

struct LevelSetParams {
  float time_step = 1.0f;
  float epsilon = 1.0f;           // Heaviside/delta width, pixels
  float data_weight = 4.0f;       // pixel-wise posterior term
  float distance_weight = 0.2f;   // mu; explicit stability needs mu * time_step <= 0.25
  float curvature_weight = 0.1f;  // nu; small: smooths the contour without shrinking blobs
  float min_gradient = 0.05f;     // floor of |grad phi| in the curvature term
  int reinit_interval = 50;       // iterations between re-initialisations to a signed distance
};

// The push constants of one dispatch over `window` of a width x height image.
gpu::LevelsetPush make_push(const LevelSetParams& params, int width, int height,
                            const cv::Rect& window);

}  // namespace slamm::objects
