// Gamma, the host half: from the per-pixel motion codes (motion_detector.h) to the contour set
// C of paper eq. 8 - motion pixels cleaned by morphology, split into disjoint regions, and every
// region of at least d1 pixels outlined with cv::findContours' Teh-Chin approximation
// (CHAIN_APPROX_TC89_L1).
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "host/core/image.h"
#include "host/verify/motion_params.h"

namespace slamm {

struct MotionRegion {
  std::vector<cv::Point> contour;  // outer boundary, Teh-Chin approximated
  int pixels = 0;                  // motion pixels in the region (after cleaning)
  int nearer = 0, farther = 0, appearance = 0;  // of those, per motion code (before cleaning)
  cv::Rect box;
};

struct MotionSegmentation {
  cv::Mat1b mask;     // 255 = motion, after cleaning; only regions of at least d1 pixels
  std::vector<MotionRegion> regions;  // largest first
};

// Throws std::invalid_argument on an empty image.
MotionSegmentation motion_regions(const Image<std::uint32_t>& codes, const MotionParams& params);

}  // namespace slamm
