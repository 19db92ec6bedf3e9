#include "host/discovery/superpixel_merge.h"

#include <algorithm>
#include <array>
#include <optional>
#include <cmath>
#include <map>
#include <queue>
#include <span>
#include <stdexcept>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "host/core/union_find.h"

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

// One surface in depth: a long boundary, continuous over nearly all of it.
bool one_surface(const Boundary& b, const MergeParams& p) {
  return b.depth_pairs >= p.min_depth_pairs &&
         static_cast<double>(b.continuous) >= p.min_surface_fraction * static_cast<double>(b.depth_pairs);
}

enum Class : int { kAbove = 0, kOnPlane = 1, kBelow = 2, kNoDepth = 3 };

struct Region {
  double size = 0;
  cv::Vec3d lab_sum = {0, 0, 0};
  std::array<double, 3> heights = {0, 0, 0};  // depth points above, on, below the plane
  void add(const Region& o) {
    size += o.size;
    lab_sum += o.lab_sum;
    for (int c = 0; c < 3; ++c) heights[static_cast<std::size_t>(c)] += o.heights[static_cast<std::size_t>(c)];
  }
  Class cls() const {
    const double total = heights[0] + heights[1] + heights[2];
    if (total <= 0) return kNoDepth;
    return static_cast<Class>(std::max_element(heights.begin(), heights.end()) - heights.begin());
  }
  cv::Vec3d mean() const { return size > 0 ? lab_sum / size : cv::Vec3d(0, 0, 0); }
};

}  // namespace

LabelVideo merge_superpixels(const DiscoveryVideo& video, const LabelVideo& superpixels, const MergeParams& params,
                             const SupportPlane* plane) {
  check_video(video);
  check_labels(video, superpixels);
  std::optional<SupportPlane> fitted;
  if (params.use_support_plane && plane == nullptr) {
    fitted = fit_support_plane(video);
    if (fitted) plane = &*fitted;
  }
  if (!params.use_support_plane) plane = nullptr;
  int regions = 0;
  for (const cv::Mat1i& l : superpixels) {
    double mx = 0;
    cv::minMaxLoc(l, nullptr, &mx);
    regions = std::max(regions, static_cast<int>(mx) + 1);
  }
  auto at = [](int i) { return static_cast<std::size_t>(i); };
  std::vector<Region> region(at(regions));
  for (std::size_t t = 0; t < superpixels.size(); ++t) {
    cv::Mat3f lab;
    video.frames[t].bgr.convertTo(lab, CV_32FC3, 1.0 / 255.0);
    cv::cvtColor(lab, lab, cv::COLOR_BGR2Lab);
    const DiscoveryFrame& f = video.frames[t];
    const Eigen::Matrix3d R = f.T_wc.linear();
    const Eigen::Vector3d o = f.T_wc.translation();
    const double fx = video.K.fx, fy = video.K.fy, cx = video.K.cx, cy = video.K.cy;
    for (int y = 0; y < superpixels[t].rows; ++y) {
      const int* l = superpixels[t][y];
      const float* z = f.depth[y];
      const cv::Vec3f* c = lab[y];
      for (int x = 0; x < superpixels[t].cols; ++x) {
        if (l[x] < 0) continue;
        Region& r = region[at(l[x])];
        r.size += 1;
        r.lab_sum += cv::Vec3d(c[x][0], c[x][1], c[x][2]);
        if (plane && z[x] > 0) {
          const double d = z[x];
          const Eigen::Vector3d p = R * Eigen::Vector3d((x - cx) / fx * d, (y - cy) / fy * d, d) + o;
          const double h = plane->height(p);
          r.heights[h > params.plane_band_m ? 0 : (h < -params.plane_band_m ? 2 : 1)] += 1;
        }
      }
    }
  }
  std::vector<std::map<int, Boundary>> nb = boundaries(video, superpixels, regions, params);

  auto distance = [&](int a, int b) {
    const cv::Vec3d d = region[at(a)].mean() - region[at(b)].mean();
    return std::sqrt(params.lightness_weight * params.lightness_weight * d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  };
  // Min-queue of candidate merges, invalidated lazily by per-segment versions.
  using Candidate = std::tuple<double, int, int, int, int>;  // distance, a, b, version a, version b
  std::priority_queue<Candidate, std::vector<Candidate>, std::greater<>> queue;
  std::vector<int> version(at(regions), 0);
  std::vector<char> alive(at(regions), 1);
  auto push = [&](int a, int b, const Boundary& s) {
    const Class ca = region[at(a)].cls(), cb = region[at(b)].cls();
    if (ca != cb && ca != kNoDepth && cb != kNoDepth) return;
    const double d = distance(a, b);
    const bool by_colour = d <= params.max_colour_distance && depth_continuous(s, params);
    const bool by_surface = plane && ca == kAbove && cb == kAbove && one_surface(s, params);
    if (by_colour || by_surface)
      queue.emplace(d, std::min(a, b), std::max(a, b), version[at(std::min(a, b))], version[at(std::max(a, b))]);
  };
  for (int a = 0; a < regions; ++a)
    for (const auto& [b, s] : nb[at(a)])
      if (a < b) push(a, b, s);
  UnionFind sets(regions);
  while (!queue.empty()) {
    const auto [d, a, b, va, vb] = queue.top();
    queue.pop();
    if (!alive[at(a)] || !alive[at(b)] || version[at(a)] != va || version[at(b)] != vb) continue;
    // Merge b into a: colour, classes, boundaries.
    region[at(a)].add(region[at(b)]);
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
