#include "host/discovery/pixel_pr.h"

#include <algorithm>
#include <map>
#include <stdexcept>
#include <utility>

namespace slamm::discovery {

FramePr frame_pr(const cv::Mat1i& discovered, const cv::Mat_<std::uint16_t>& truth) {
  if (discovered.size() != truth.size()) throw std::invalid_argument("frame_pr: label and mask sizes differ");
  FramePr r;
  std::map<int, std::map<std::uint16_t, std::size_t>> overlap;  // segment -> object -> pixels
  for (int y = 0; y < truth.rows; ++y)
    for (int x = 0; x < truth.cols; ++x) {
      const std::uint16_t id = truth(y, x);
      if (is_robot_id(id)) continue;
      if (is_object_id(id)) ++r.truth;
      const int label = discovered(y, x);
      if (label < 0) continue;
      ++r.called;
      if (is_object_id(id)) ++overlap[label][id];
    }
  for (const auto& [label, objects] : overlap) {
    std::size_t best = 0;
    for (const auto& [id, pixels] : objects) best = std::max(best, pixels);
    r.matched += best;
  }
  if (r.called > 0) r.precision = static_cast<double>(r.matched) / static_cast<double>(r.called);
  if (r.truth > 0) r.recall = static_cast<double>(r.matched) / static_cast<double>(r.truth);
  r.f1 = r.precision + r.recall > 0 ? 2 * r.precision * r.recall / (r.precision + r.recall) : 0;
  return r;
}

VideoPr video_pr(const LabelVideo& discovered, const MaskVideo& truth) {
  if (discovered.size() != truth.size())
    throw std::invalid_argument("video_pr: label and mask videos differ in length");
  VideoPr v;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    v.frames.push_back(frame_pr(discovered[t], truth[t]));
    v.precision_mean += v.frames.back().precision;
    v.recall_mean += v.frames.back().recall;
    v.f1_mean += v.frames.back().f1;
  }
  if (!v.frames.empty()) {
    const auto n = static_cast<double>(v.frames.size());
    v.precision_mean /= n;
    v.recall_mean /= n;
    v.f1_mean /= n;
  }
  return v;
}

std::vector<ItemCoverage> item_coverage(const LabelVideo& discovered, const MaskVideo& truth) {
  if (discovered.size() != truth.size())
    throw std::invalid_argument("item_coverage: label and mask videos differ in length");
  std::map<std::uint16_t, ItemCoverage> items;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    if (discovered[t].size() != truth[t].size()) throw std::invalid_argument("item_coverage: label and mask sizes differ");
    std::map<int, std::map<std::uint16_t, std::size_t>> overlap;  // segment -> item -> pixels
    for (int y = 0; y < truth[t].rows; ++y)
      for (int x = 0; x < truth[t].cols; ++x) {
        const std::uint16_t id = truth[t](y, x);
        if (!is_object_id(id)) continue;
        ++items[id].truth;
        if (const int label = discovered[t](y, x); label >= 0) ++overlap[label][id];
      }
    for (const auto& [label, objects] : overlap) {
      const auto best = std::max_element(objects.begin(), objects.end(),
                                         [](const auto& a, const auto& b) { return a.second < b.second; });
      items[best->first].matched += best->second;
    }
  }
  std::vector<ItemCoverage> out;
  for (auto& [id, c] : items) {
    c.id = id;
    c.recall = c.truth > 0 ? static_cast<double>(c.matched) / static_cast<double>(c.truth) : 0.0;
    out.push_back(c);
  }
  return out;
}

std::vector<SegmentPurity> segment_purity(const LabelVideo& discovered, const MaskVideo& truth) {
  if (discovered.size() != truth.size())
    throw std::invalid_argument("segment_purity: label and mask videos differ in length");
  std::map<int, SegmentPurity> segments;
  std::map<int, std::map<std::uint16_t, std::size_t>> on_items;
  for (std::size_t t = 0; t < truth.size(); ++t) {
    if (discovered[t].size() != truth[t].size())
      throw std::invalid_argument("segment_purity: label and mask sizes differ");
    for (int y = 0; y < truth[t].rows; ++y)
      for (int x = 0; x < truth[t].cols; ++x) {
        const int label = discovered[t](y, x);
        const std::uint16_t id = truth[t](y, x);
        if (label < 0 || is_robot_id(id)) continue;
        SegmentPurity& s = segments[label];
        ++s.pixels;
        if (is_object_id(id))
          ++on_items[label][id];
        else
          ++s.background;
      }
  }
  std::vector<SegmentPurity> out;
  for (auto& [label, s] : segments) {
    s.label = label;
    for (const auto& [id, pixels] : on_items[label])
      if (pixels > s.item_pixels) {
        s.item = id;
        s.item_pixels = pixels;
      }
    out.push_back(s);
  }
  return out;
}

}  // namespace slamm::discovery
