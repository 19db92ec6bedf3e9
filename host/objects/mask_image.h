// Masks of the 2D model are Image<std::uint32_t> (one uint per pixel, non-zero = set: the
// layout the GPU reads and writes); OpenCV's morphology and distance transforms want 8-bit
// Mats. These convert between the two.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>

#include "host/core/image.h"

namespace slamm::objects {

// 255 where the mask is non-zero, 0 elsewhere.
cv::Mat1b to_mat(const Image<std::uint32_t>& mask);
// 1 where the Mat is non-zero, 0 elsewhere.
Image<std::uint32_t> from_mat(const cv::Mat1b& mask);

}  // namespace slamm::objects
