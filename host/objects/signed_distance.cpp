#include "host/objects/signed_distance.h"

#include <opencv2/imgproc.hpp>

#include "host/objects/mask_image.h"

namespace slamm::objects {

Image<float> signed_distance(const Image<std::uint32_t>& mask) {
  const cv::Mat1b inside = to_mat(mask);
  const int set = cv::countNonZero(inside);
  const auto far = static_cast<float>(mask.width + mask.height);
  if (set == 0 || set == static_cast<int>(mask.size())) {
    return Image<float>(mask.width, mask.height, set == 0 ? far : -far);
  }
  // distanceTransform measures to the nearest zero pixel: run it on each side to get every
  // pixel's distance to the nearest pixel of the other side (>= 1), then move the zero level
  // half a pixel back onto the boundary.
  cv::Mat1f to_inside, to_outside;
  cv::distanceTransform(~inside, to_inside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::distanceTransform(inside, to_outside, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  Image<float> phi(mask.width, mask.height);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      phi.at(x, y) = mask.at(x, y) != 0 ? 0.5f - to_outside(y, x) : to_inside(y, x) - 0.5f;
    }
  }
  return phi;
}

}  // namespace slamm::objects
