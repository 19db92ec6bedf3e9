#include "host/objects/tracking_domain.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "host/objects/mask_image.h"

namespace slamm::objects {
namespace {

TrackingDomain inflate(const cv::Mat1b& set, float margin) {
  if (margin < 0.0f) throw std::invalid_argument("tracking domain: negative margin");
  if (cv::countNonZero(set) == 0) return {Image<std::uint32_t>(set.cols, set.rows), cv::Rect()};
  // A dilation by a disc of radius `margin`, done as a threshold on the exact distance to the
  // set: linear in the pixels whatever the margin, where a structuring element grows with it.
  cv::Mat1f distance;
  cv::distanceTransform(~set, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::Mat1b inside;
  cv::compare(distance, margin, inside, cv::CMP_LE);
  return {from_mat(inside), cv::boundingRect(inside)};
}

}  // namespace

TrackingDomain inflate_mask(const Image<std::uint32_t>& region, float margin) {
  return inflate(to_mat(region), margin);
}

TrackingDomain inflate_contour(const std::vector<cv::Point>& contour, int width, int height,
                               float margin) {
  cv::Mat1b region(height, width, std::uint8_t{0});
  if (!contour.empty())
    cv::fillPoly(region, std::vector<std::vector<cv::Point>>{contour}, cv::Scalar(255));
  return inflate(region, margin);
}

}  // namespace slamm::objects
