#include "host/verify/motion_contours.h"

#include <algorithm>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "motion_push.h"

namespace slamm {
namespace {

cv::Mat disc(int radius) {
  return cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * radius + 1, 2 * radius + 1));
}

}  // namespace

MotionSegmentation motion_regions(const Image<std::uint32_t>& codes, const MotionParams& params) {
  if (codes.width <= 0 || codes.height <= 0) throw std::invalid_argument("motion regions: empty code image");
  const cv::Mat1i raw(codes.height, codes.width, reinterpret_cast<int*>(const_cast<std::uint32_t*>(codes.pixels.data())));
  cv::Mat1b motion;
  cv::compare(raw, cv::Scalar(static_cast<int>(SLAMM_MOTION_NONE)), motion, cv::CMP_NE);
  if (params.open_radius > 0) cv::morphologyEx(motion, motion, cv::MORPH_OPEN, disc(params.open_radius));
  if (params.close_radius > 0) cv::morphologyEx(motion, motion, cv::MORPH_CLOSE, disc(params.close_radius));

  cv::Mat1i labels;
  cv::Mat stats, centroids;
  const int count = cv::connectedComponentsWithStats(motion, labels, stats, centroids, 8, CV_32S);
  MotionSegmentation out;
  out.mask = cv::Mat1b(motion.size(), std::uint8_t{0});
  for (int label = 1; label < count; ++label) {
    const int area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area < params.min_pixels) continue;
    MotionRegion region;
    region.pixels = area;
    region.box = cv::Rect(stats.at<int>(label, cv::CC_STAT_LEFT), stats.at<int>(label, cv::CC_STAT_TOP),
                          stats.at<int>(label, cv::CC_STAT_WIDTH), stats.at<int>(label, cv::CC_STAT_HEIGHT));
    cv::Mat1b inside;
    cv::compare(labels(region.box), cv::Scalar(label), inside, cv::CMP_EQ);
    out.mask(region.box).setTo(255, inside);
    for (int y = 0; y < region.box.height; ++y) {
      for (int x = 0; x < region.box.width; ++x) {
        if (!inside(y, x)) continue;
        switch (static_cast<std::uint32_t>(raw(region.box.y + y, region.box.x + x))) {
          case SLAMM_MOTION_NEARER: ++region.nearer; break;
          case SLAMM_MOTION_FARTHER: ++region.farther; break;
          case SLAMM_MOTION_APPEARANCE: ++region.appearance; break;
          default: break;
        }
      }
    }
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(inside.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_TC89_L1, region.box.tl());
    // One component has one outer boundary; take the longest should rounding split it.
    const auto longest = std::max_element(contours.begin(), contours.end(),
                                          [](const auto& a, const auto& b) { return a.size() < b.size(); });
    if (longest != contours.end()) region.contour = std::move(*longest);
    out.regions.push_back(std::move(region));
  }
  std::sort(out.regions.begin(), out.regions.end(), [](const auto& a, const auto& b) { return a.pixels > b.pixels; });
  return out;
}

}  // namespace slamm
