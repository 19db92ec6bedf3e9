// G: the tracking domain Omega of an object in one frame, the region its level set may evolve
// in: the matched contour (or region mask) inflated by a margin, so that the object's true
// outline is inside even where the contour cut into it or the object moved since.
#pragma once

#include <cstdint>
#include <opencv2/core/types.hpp>
#include <vector>

#include "host/core/image.h"

namespace slamm::objects {

struct TrackingDomain {
  Image<std::uint32_t> mask;  // image-sized, 1 inside Omega
  cv::Rect box;  // the bounding box of mask's set pixels, inside the image (empty: none)
};

// Omega = the pixels within `margin` pixels (Euclidean) of a set pixel of `region`.
TrackingDomain inflate_mask(const Image<std::uint32_t>& region, float margin);

// Omega of a closed contour (the polygon and its inside; points may lie outside the image) in a
// width x height image.
TrackingDomain inflate_contour(const std::vector<cv::Point>& contour, int width, int height,
                               float margin);

}  // namespace slamm::objects
