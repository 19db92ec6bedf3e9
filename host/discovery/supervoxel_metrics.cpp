#include "host/discovery/supervoxel_metrics.h"

#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

namespace slamm::discovery {
namespace {

void check_same_shape(const LabelVideo& labels, const MaskVideo& truth) {
  if (labels.size() != truth.size()) throw std::invalid_argument("label and mask videos differ in length");
  for (std::size_t t = 0; t < labels.size(); ++t)
    if (labels[t].size() != truth[t].size())
      throw std::invalid_argument("label and mask frame " + std::to_string(t) + " differ in size");
}

// Within-frame boundary: the right or lower neighbour differs.
template <class T>
cv::Mat1b spatial_boundary(const cv::Mat_<T>& m) {
  cv::Mat1b b(m.size(), 0);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      if ((x + 1 < m.cols && m(y, x + 1) != m(y, x)) || (y + 1 < m.rows && m(y + 1, x) != m(y, x))) b(y, x) = 255;
  return b;
}

// Between-frame boundary of frame t: the same pixel of frame t+1 differs.
template <class T>
cv::Mat1b temporal_boundary(const cv::Mat_<T>& now, const cv::Mat_<T>& next) {
  cv::Mat1b b(now.size(), 0);
  for (int y = 0; y < now.rows; ++y)
    for (int x = 0; x < now.cols; ++x)
      if (now(y, x) != next(y, x)) b(y, x) = 255;
  return b;
}

double ratio(std::size_t num, std::size_t den) {
  return den == 0 ? 1.0 : static_cast<double>(num) / static_cast<double>(den);
}

}  // namespace

double undersegmentation_error(const LabelVideo& labels, const MaskVideo& truth) {
  check_same_shape(labels, truth);
  std::unordered_map<int, std::size_t> supervoxel_size;
  std::map<std::uint16_t, std::size_t> segment_size;
  std::map<std::uint16_t, std::vector<int>> overlapping;  // segment -> supervoxels meeting it
  std::unordered_map<std::uint64_t, bool> seen_pair;
  // Pixels are counted in runs of one (segment, supervoxel) pair along each row, so the maps are
  // touched once per run rather than once per pixel.
  const auto add = [&](std::uint16_t g, int s, std::size_t run) {
    segment_size[g] += run;
    if (s < 0) return;
    supervoxel_size[s] += run;
    const std::uint64_t key = (std::uint64_t{g} << 32) | static_cast<std::uint32_t>(s);
    if (!seen_pair[key]) {
      seen_pair[key] = true;
      overlapping[g].push_back(s);
    }
  };
  for (std::size_t t = 0; t < labels.size(); ++t)
    for (int y = 0; y < truth[t].rows; ++y) {
      const std::uint16_t* g = truth[t][y];
      const int* s = labels[t][y];
      for (int x0 = 0; x0 < truth[t].cols;) {
        int x1 = x0 + 1;
        while (x1 < truth[t].cols && g[x1] == g[x0] && s[x1] == s[x0]) ++x1;
        add(g[x0], s[x0], static_cast<std::size_t>(x1 - x0));
        x0 = x1;
      }
    }
  if (segment_size.empty()) return 0;
  double sum = 0;
  for (const auto& [g, size] : segment_size) {
    std::size_t covered = 0;
    for (const int s : overlapping[g]) covered += supervoxel_size[s];
    sum += (static_cast<double>(covered) - static_cast<double>(size)) / static_cast<double>(size);
  }
  return sum / static_cast<double>(segment_size.size());
}

BoundaryRecall boundary_recall(const LabelVideo& labels, const MaskVideo& truth, int tolerance_px) {
  check_same_shape(labels, truth);
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, {2 * tolerance_px + 1, 2 * tolerance_px + 1});
  std::size_t spatial_total = 0, spatial_hit = 0, total = 0, hit = 0;
  for (std::size_t t = 0; t < labels.size(); ++t) {
    cv::Mat1b gt_spatial = spatial_boundary(truth[t]), seg = spatial_boundary(labels[t]);
    cv::Mat1b seg_spatial_near;
    cv::dilate(seg, seg_spatial_near, kernel);
    spatial_total += static_cast<std::size_t>(cv::countNonZero(gt_spatial));
    spatial_hit += static_cast<std::size_t>(cv::countNonZero(gt_spatial & seg_spatial_near));
    cv::Mat1b gt = gt_spatial;
    if (t + 1 < labels.size()) {
      gt = gt | temporal_boundary(truth[t], truth[t + 1]);
      seg = seg | temporal_boundary(labels[t], labels[t + 1]);
    }
    cv::Mat1b seg_near;
    cv::dilate(seg, seg_near, kernel);
    total += static_cast<std::size_t>(cv::countNonZero(gt));
    hit += static_cast<std::size_t>(cv::countNonZero(gt & seg_near));
  }
  return {ratio(hit, total), ratio(spatial_hit, spatial_total)};
}

}  // namespace slamm::discovery
