#include "host/discovery/overlay.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cstdint>
#include <string>

namespace slamm::discovery {
namespace {

// A fixed, well-spread colour per label (a hash), so that the same spatio-temporal segment has
// the same colour in every frame.
cv::Vec3b label_colour(int label) {
  std::uint32_t h = static_cast<std::uint32_t>(label) * 2654435761u;
  h ^= h >> 15;
  return {static_cast<std::uint8_t>(64 + (h & 0xbf)), static_cast<std::uint8_t>(64 + ((h >> 8) & 0xbf)),
          static_cast<std::uint8_t>(64 + ((h >> 16) & 0xbf))};
}

}  // namespace

cv::Mat3b draw_overlay(const cv::Mat3b& bgr, const cv::Mat1i& labels, const std::vector<Candidate>& candidates,
                       std::size_t frame_index) {
  std::vector<int> kept;
  for (const Candidate& c : candidates)
    if (c.contours.count(frame_index) > 0) kept.push_back(c.label);
  std::sort(kept.begin(), kept.end());
  cv::Mat3b out(bgr.size());
  for (int y = 0; y < bgr.rows; ++y)
    for (int x = 0; x < bgr.cols; ++x) {
      const int l = labels(y, x);
      const bool candidate = std::binary_search(kept.begin(), kept.end(), l);
      const float alpha = l < 0 ? 0.0f : candidate ? 0.6f : 0.3f;
      const cv::Vec3b tint = label_colour(l);
      for (int c = 0; c < 3; ++c)
        out(y, x)[c] = cv::saturate_cast<std::uint8_t>((1 - alpha) * static_cast<float>(bgr(y, x)[c]) +
                                                       alpha * static_cast<float>(tint[c]));
      const bool edge = (x + 1 < bgr.cols && labels(y, x + 1) != l) || (y + 1 < bgr.rows && labels(y + 1, x) != l);
      if (edge) out(y, x) = cv::Vec3b(40, 40, 40);
    }
  for (const Candidate& c : candidates) {
    const auto it = c.contours.find(frame_index);
    if (it == c.contours.end() || it->second.empty()) continue;
    cv::drawContours(out, it->second, -1, cv::Scalar(0, 255, 255), 2, cv::LINE_AA);
    const cv::Rect box = cv::boundingRect(it->second.front());
    cv::putText(out, std::to_string(c.id), box.tl() + cv::Point(2, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
    cv::putText(out, std::to_string(c.id), box.tl() + cv::Point(2, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 255, 255), 1, cv::LINE_AA);
  }
  return out;
}

}  // namespace slamm::discovery
