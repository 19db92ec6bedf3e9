#include "host/discovery/label_upsampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace slamm::discovery {
namespace {

// Mean Lab colour and depth of every label within one working frame.
struct SegmentMeans {
  std::vector<cv::Vec3f> lab;
  std::vector<float> depth;  // 0 when no valid depth
};

SegmentMeans segment_means(const cv::Mat3f& lab, const cv::Mat1f& depth, const cv::Mat1i& labels, int count) {
  const auto n = static_cast<std::size_t>(count);
  std::vector<cv::Vec3d> sum(n, cv::Vec3d(0, 0, 0));
  std::vector<double> dsum(n, 0);
  std::vector<int> c(n, 0), dc(n, 0);
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const auto l = static_cast<std::size_t>(labels(y, x));
      sum[l] += cv::Vec3d(lab(y, x));
      ++c[l];
      if (depth(y, x) > 0) {
        dsum[l] += double{depth(y, x)};
        ++dc[l];
      }
    }
  SegmentMeans m{std::vector<cv::Vec3f>(n), std::vector<float>(n, 0.0f)};
  for (std::size_t l = 0; l < n; ++l) {
    if (c[l] > 0) m.lab[l] = cv::Vec3f(sum[l] / c[l]);
    if (dc[l] > 0) m.depth[l] = static_cast<float>(dsum[l] / dc[l]);
  }
  return m;
}

}  // namespace

LabelVideo upsample_labels(const DiscoveryVideo& video, const WorkingVideo& work, const LabelVideo& low,
                           const UpsamplingParams& params) {
  if (low.size() != video.frames.size()) throw std::invalid_argument("upsample_labels: one label map per frame");
  int count = 0;
  for (const cv::Mat1i& l : low) {
    if (l.rows != work.height || l.cols != work.width)
      throw std::invalid_argument("upsample_labels: label map of the wrong size");
    double mn = 0, mx = 0;
    cv::minMaxLoc(l, &mn, &mx);
    if (mn < 0) throw std::invalid_argument("upsample_labels: unlabelled working pixels");
    count = std::max(count, static_cast<int>(mx) + 1);
  }
  const double f = work.factor;
  const float ic2 = static_cast<float>(1.0 / (params.sigma_colour * params.sigma_colour));
  const float id2 = static_cast<float>(1.0 / (params.sigma_depth * params.sigma_depth));
  const float ip2 = static_cast<float>(1.0 / (params.sigma_position * params.sigma_position));
  LabelVideo out;
  for (std::size_t t = 0; t < low.size(); ++t) {
    const DiscoveryFrame& frame = video.frames[t];
    const SegmentMeans means = segment_means(work.lab[t], work.depth[t], low[t], count);
    cv::Mat3f lab;
    frame.bgr.convertTo(lab, CV_32FC3, 1.0 / 255.0);
    cv::cvtColor(lab, lab, cv::COLOR_BGR2Lab);
    cv::Mat1i full(frame.bgr.rows, frame.bgr.cols);
    for (int y = 0; y < full.rows; ++y) {
      const double fy = std::clamp((y + 0.5) / f - 0.5, 0.0, work.height - 1.0);
      const int yc = std::clamp(static_cast<int>(std::lround(fy)), 0, work.height - 1);
      const int ylo = std::max(yc - params.reach, 0), yhi = std::min(yc + params.reach, work.height - 1);
      for (int x = 0; x < full.cols; ++x) {
        const double fx = std::clamp((x + 0.5) / f - 0.5, 0.0, work.width - 1.0);
        const int xc = std::clamp(static_cast<int>(std::lround(fx)), 0, work.width - 1);
        const int xlo = std::max(xc - params.reach, 0), xhi = std::min(xc + params.reach, work.width - 1);
        const cv::Vec3f c = lab(y, x);
        const float d = frame.depth(y, x);
        float best_cost = std::numeric_limits<float>::max();
        int best = low[t](yc, xc);
        for (int yy = ylo; yy <= yhi; ++yy)
          for (int xx = xlo; xx <= xhi; ++xx) {
            const int l = low[t](yy, xx);
            const auto li = static_cast<std::size_t>(l);
            const cv::Vec3f dc = c - means.lab[li];
            const float ex = static_cast<float>(fx - xx), ey = static_cast<float>(fy - yy);
            float cost = dc.dot(dc) * ic2 + (ex * ex + ey * ey) * ip2;
            if (d > 0 && means.depth[li] > 0) cost += (d - means.depth[li]) * (d - means.depth[li]) * id2;
            if (cost < best_cost) {
              best_cost = cost;
              best = l;
            }
          }
        full(y, x) = best;
      }
    }
    // Every label of the working frame stays in the full frame: one that lost all its pixels
    // (a piece of mixed pixels along an edge, each closer to a neighbour's colour) keeps the
    // full-resolution pixel at the centre of each of its working pixels. Segment counts and
    // hierarchies (GBH) stay what they were at the working resolution.
    std::vector<char> present(static_cast<std::size_t>(count), 0);
    for (auto it = full.begin(); it != full.end(); ++it) present[static_cast<std::size_t>(*it)] = 1;
    for (int yy = 0; yy < work.height; ++yy)
      for (int xx = 0; xx < work.width; ++xx) {
        const int l = low[t](yy, xx);
        if (present[static_cast<std::size_t>(l)] != 0) continue;
        const int y = std::min(yy * work.factor + work.factor / 2, full.rows - 1);
        const int x = std::min(xx * work.factor + work.factor / 2, full.cols - 1);
        full(y, x) = l;
      }
    out.push_back(full);
  }
  return out;
}

}  // namespace slamm::discovery
