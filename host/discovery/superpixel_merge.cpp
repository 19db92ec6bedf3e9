#include "host/discovery/superpixel_merge.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <span>
#include <stdexcept>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "host/discovery/histogram_distance.h"
#include "host/discovery/region_histograms.h"
#include "host/discovery/union_find.h"

namespace slamm::discovery {
namespace {

struct Boundary {
  int pairs = 0;        // 4-neighbour pixel pairs along it
  int depth_pairs = 0;  // of which with valid probe depths on both sides
  int continuous = 0;   // of which continuous in depth
  void add(const Boundary& o) {
    pairs += o.pairs;
    depth_pairs += o.depth_pairs;
    continuous += o.continuous;
  }
};

// Boundary statistics of every adjacent pair of segments, per segment: neighbours[a][b].
// std::map keeps the visiting order (and so the merge order) independent of hashing.
std::vector<std::map<int, Boundary>> boundaries(const DiscoveryVideo& video, const LabelVideo& labels, int regions,
                                                const MergeParams& p) {
  std::vector<std::map<int, Boundary>> nb(static_cast<std::size_t>(regions));
  for (std::size_t t = 0; t < labels.size(); ++t) {
    const cv::Mat1i& l = labels[t];
    const cv::Mat1f& z = video.frames[t].depth;
    for (int y = 0; y < l.rows; ++y)
      for (int x = 0; x < l.cols; ++x) {
        const int a = l(y, x);
        if (a < 0) continue;
        for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}}) {
          const int xn = x + dx, yn = y + dy;
          if (xn >= l.cols || yn >= l.rows) continue;
          const int b = l(yn, xn);
          if (b < 0 || b == a) continue;
          Boundary s;
          s.pairs = 1;
          const int xa = x - dx * p.depth_probe, ya = y - dy * p.depth_probe;
          const int xb = xn + dx * p.depth_probe, yb = yn + dy * p.depth_probe;
          if (xa >= 0 && ya >= 0 && xb < l.cols && yb < l.rows && l(ya, xa) == a && l(yb, xb) == b && z(ya, xa) > 0 &&
              z(yb, xb) > 0) {
            s.depth_pairs = 1;
            const double za = z(ya, xa), zb = z(yb, xb);
            const double tol = p.depth_jump_m + p.depth_jump_relative * 0.5 * (za + zb);
            s.continuous = std::abs(za - zb) <= tol ? 1 : 0;
          }
          nb[static_cast<std::size_t>(a)][b].add(s);
          nb[static_cast<std::size_t>(b)][a].add(s);
        }
      }
  }
  return nb;
}

bool depth_continuous(const Boundary& b, const MergeParams& p) {
  if (b.depth_pairs < p.min_depth_pairs) return true;
  return static_cast<double>(b.continuous) >= p.min_continuous_fraction * static_cast<double>(b.depth_pairs);
}

}  // namespace

LabelVideo merge_superpixels(const DiscoveryVideo& video, const LabelVideo& superpixels, const MergeParams& params) {
  check_video(video);
  check_labels(video, superpixels);
  int regions = 0;
  for (const cv::Mat1i& l : superpixels) {
    double mx = 0;
    cv::minMaxLoc(l, nullptr, &mx);
    regions = std::max(regions, static_cast<int>(mx) + 1);
  }
  std::vector<cv::Mat3f> lab;
  std::vector<double> size(static_cast<std::size_t>(regions), 0);
  for (std::size_t t = 0; t < superpixels.size(); ++t) {
    cv::Mat3f f;
    video.frames[t].bgr.convertTo(f, CV_32FC3, 1.0 / 255.0);
    cv::cvtColor(f, f, cv::COLOR_BGR2Lab);
    lab.push_back(f);
    for (int y = 0; y < superpixels[t].rows; ++y)
      for (int x = 0; x < superpixels[t].cols; ++x)
        if (superpixels[t](y, x) >= 0) size[static_cast<std::size_t>(superpixels[t](y, x))] += 1;
  }
  RegionHistograms hist = lab_histograms(lab, superpixels, regions, params.bins_per_channel);
  std::vector<std::map<int, Boundary>> nb = boundaries(video, superpixels, regions, params);

  auto at = [](int i) { return static_cast<std::size_t>(i); };
  auto distance = [&](int a, int b) {
    return chi_squared_distance(std::span<const float>(hist.of(a), at(hist.bins)),
                                std::span<const float>(hist.of(b), at(hist.bins)));
  };
  // Min-queue of candidate merges, invalidated lazily by per-segment versions.
  using Candidate = std::tuple<double, int, int, int, int>;  // distance, a, b, version a, version b
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> queue;
  std::vector<int> version(at(regions), 0);
  std::vector<char> alive(at(regions), 1);
  auto push = [&](int a, int b, const Boundary& s) {
    if (!depth_continuous(s, params)) return;
    const double d = distance(a, b);
    if (d <= params.max_colour_distance) queue.emplace(d, std::min(a, b), std::max(a, b), version[at(std::min(a, b))], version[at(std::max(a, b))]);
  };
  for (int a = 0; a < regions; ++a)
    for (const auto& [b, s] : nb[at(a)])
      if (a < b) push(a, b, s);
  UnionFind sets(regions);
  while (!queue.empty()) {
    const auto [d, a, b, va, vb] = queue.top();
    queue.pop();
    if (!alive[at(a)] || !alive[at(b)] || version[at(a)] != va || version[at(b)] != vb) continue;
    // Merge b into a: histogram, size, boundaries.
    merge_histograms(hist, a, b, size[at(a)], size[at(b)]);
    size[at(a)] += size[at(b)];
    alive[at(b)] = 0;
    sets.unite(a, b);
    nb[at(a)].erase(b);
    for (const auto& [c, s] : nb[at(b)]) {
      if (c == a) continue;
      nb[at(a)][c].add(s);
      nb[at(c)].erase(b);
      nb[at(c)][a] = nb[at(a)][c];
    }
    nb[at(b)].clear();
    ++version[at(a)];
    for (const auto& [c, s] : nb[at(a)]) push(a, c, s);
  }
  // Compact ids over the segments that occur, in order of first pixel.
  std::vector<int> id(at(regions), -1);
  int next = 0;
  LabelVideo out;
  for (const cv::Mat1i& l : superpixels) {
    cv::Mat1i m(l.size());
    for (int y = 0; y < l.rows; ++y)
      for (int x = 0; x < l.cols; ++x) {
        if (l(y, x) < 0) {
          m(y, x) = -1;
          continue;
        }
        const int r = sets.find(l(y, x));
        if (id[at(r)] < 0) id[at(r)] = next++;
        m(y, x) = id[at(r)];
      }
    out.push_back(m);
  }
  return out;
}

}  // namespace slamm::discovery
