// The level set's embedding function from a mask: a 2D signed distance, negative inside (the
// foreground is phi <= 0) and positive outside, with the zero level half-way between the
// boundary pixels of the two sides, so |grad phi| = 1 across the contour too.
#pragma once

#include <cstdint>

#include "host/core/image.h"

namespace slamm::objects {

// Exact Euclidean distances (OpenCV's DIST_MASK_PRECISE). A mask with no foreground (or no
// background) has no contour: every pixel gets +(width + height) (or minus that), farther than
// any contour inside the image could be.
Image<float> signed_distance(const Image<std::uint32_t>& mask);

}  // namespace slamm::objects
