#include "host/discovery/region_histograms.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <span>
#include <stdexcept>

#include "host/discovery/histogram_distance.h"

namespace slamm::discovery {
namespace {

// Adds weight w at value v of a histogram of n bins over [lo, hi], split linearly between the
// two nearest bin centres (clamped at the ends).
void add_soft(float* h, int n, float lo, float hi, float v, float w) {
  const float pos = std::clamp((v - lo) / (hi - lo) * static_cast<float>(n) - 0.5f, 0.0f, static_cast<float>(n - 1));
  const int i0 = static_cast<int>(pos);
  const int i1 = std::min(i0 + 1, n - 1);
  const float f = pos - static_cast<float>(i0);
  h[i0] += w * (1 - f);
  h[i1] += w * f;
}

// Circular variant for angles: the last bin's upper neighbour is the first.
void add_soft_circular(float* h, int n, float turns, float w) {
  const float pos = turns * static_cast<float>(n) - 0.5f;
  const float fl = std::floor(pos);
  const int i0 = ((static_cast<int>(fl) % n) + n) % n;
  const int i1 = (i0 + 1) % n;
  const float f = pos - fl;
  h[i0] += w * (1 - f);
  h[i1] += w * f;
}

void check(const std::vector<cv::Mat1i>& labels, std::size_t frames, int regions, int bins) {
  if (labels.size() != frames) throw std::invalid_argument("region histograms: one label map per frame");
  if (regions < 0 || bins < 1) throw std::invalid_argument("region histograms: bad region or bin count");
}

void normalise_all(RegionHistograms& h) {
  for (int r = 0; r < h.regions; ++r) normalise_histogram(std::span<float>(h.of(r), static_cast<std::size_t>(h.bins)));
}

}  // namespace

RegionHistograms lab_histograms(const std::vector<cv::Mat3f>& lab, const std::vector<cv::Mat1i>& labels, int regions,
                                int bins_per_channel) {
  check(labels, lab.size(), regions, bins_per_channel);
  const int n = bins_per_channel;
  RegionHistograms h{regions, 3 * n, std::vector<float>(static_cast<std::size_t>(regions) * static_cast<std::size_t>(3 * n), 0.0f)};
  for (std::size_t t = 0; t < lab.size(); ++t)
    for (int y = 0; y < lab[t].rows; ++y)
      for (int x = 0; x < lab[t].cols; ++x) {
        const int r = labels[t](y, x);
        if (r < 0) continue;
        if (r >= regions) throw std::invalid_argument("region histograms: label beyond the region count");
        float* p = h.of(r);
        const cv::Vec3f c = lab[t](y, x);
        add_soft(p, n, 0, 100, c[0], 1);
        add_soft(p + n, n, -128, 128, c[1], 1);
        add_soft(p + 2 * n, n, -128, 128, c[2], 1);
      }
  normalise_all(h);
  return h;
}

RegionHistograms flow_histograms(const std::vector<cv::Mat2f>& flow, const std::vector<cv::Mat1i>& labels, int regions,
                                 int bins, float still_px) {
  check(labels, flow.size(), regions, bins);
  RegionHistograms h{regions, bins + 1,
                     std::vector<float>(static_cast<std::size_t>(regions) * static_cast<std::size_t>(bins + 1), 0.0f)};
  for (std::size_t t = 0; t < flow.size(); ++t) {
    if (flow[t].empty()) continue;
    for (int y = 0; y < flow[t].rows; ++y)
      for (int x = 0; x < flow[t].cols; ++x) {
        const int r = labels[t](y, x);
        if (r < 0) continue;
        if (r >= regions) throw std::invalid_argument("region histograms: label beyond the region count");
        const cv::Vec2f f = flow[t](y, x);
        const float mag = std::hypot(f[0], f[1]);
        float* p = h.of(r);
        if (!(mag >= still_px)) {
          p[bins] += 1;  // also NaN flow: counted as still rather than dropped
          continue;
        }
        const float turns = std::atan2(f[1], f[0]) / (2 * std::numbers::pi_v<float>) + 1.0f;
        add_soft_circular(p, bins, turns - std::floor(turns), 1);
      }
  }
  normalise_all(h);
  return h;
}

void merge_histograms(RegionHistograms& h, int into, int from, double size_into, double size_from) {
  const double total = size_into + size_from;
  if (total <= 0) return;
  float* a = h.of(into);
  const float* b = h.of(from);
  for (int i = 0; i < h.bins; ++i)
    a[i] = static_cast<float>((double{a[i]} * size_into + double{b[i]} * size_from) / total);
}

}  // namespace slamm::discovery
