#include "host/discovery/gbh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>

#include "host/discovery/felzenszwalb_merge.h"
#include "host/discovery/histogram_distance.h"
#include "host/discovery/label_upsampling.h"
#include "host/discovery/region_histograms.h"
#include "host/discovery/video_graph.h"
#include "host/discovery/working_video.h"

namespace slamm::discovery {
namespace {

auto at(int i) { return static_cast<std::size_t>(i); }

void check_params(const GbhParams& p) {
  if (p.downsample < 1 || p.smoothing_sigma < 0 || p.temporal_radius < 0 || !(p.voxel_k > 0) || p.voxel_min_size < 0 ||
      p.colour_bins < 1 || p.flow_bins < 1 || !(p.region_k > 0) || !(p.growth >= 1) || p.max_levels < 0 ||
      p.target_segments < 1)
    throw std::invalid_argument("GBH: parameters out of range");
}

// Unique adjacent pairs (a < b) of the segments that `id` assigns to the two ends of each pair
// (pixel pairs of the voxel graph at level 0, adjacent segments above).
std::vector<std::pair<int, int>> adjacency(const std::vector<std::pair<int, int>>& node_pairs, const std::vector<int>& id) {
  std::vector<std::uint64_t> keys;
  keys.reserve(node_pairs.size());
  for (const auto& [a, b] : node_pairs) {
    const int x = id[at(a)], y = id[at(b)];
    if (x == y) continue;
    keys.push_back((std::uint64_t{static_cast<std::uint32_t>(std::min(x, y))} << 32) | static_cast<std::uint32_t>(std::max(x, y)));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  std::vector<std::pair<int, int>> out;
  out.reserve(keys.size());
  for (std::uint64_t k : keys) out.emplace_back(static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu));
  return out;
}

// Histograms of the merged segments: size-weighted means of their members'.
RegionHistograms pool(const RegionHistograms& h, const std::vector<int>& parent, const std::vector<double>& size,
                      int count) {
  RegionHistograms out{count, h.bins, std::vector<float>(at(count) * at(h.bins), 0.0f)};
  std::vector<double> total(at(count), 0);
  for (int r = 0; r < h.regions; ++r) {
    float* o = out.of(parent[at(r)]);
    const float* i = h.of(r);
    for (int b = 0; b < h.bins; ++b) o[b] += static_cast<float>(double{i[b]} * size[at(r)]);
    total[at(parent[at(r)])] += size[at(r)];
  }
  for (int r = 0; r < count; ++r)
    if (total[at(r)] > 0)
      for (int b = 0; b < h.bins; ++b) out.of(r)[b] = static_cast<float>(double{out.of(r)[b]} / total[at(r)]);
  return out;
}

}  // namespace

LabelVideo GbhHierarchy::level(int l) const {
  if (l < 0 || l >= size()) throw std::out_of_range("GBH hierarchy has no level " + std::to_string(l));
  LabelVideo out;
  const std::vector<int>& map = levels[at(l)];
  for (const cv::Mat1i& b : base) {
    cv::Mat1i m(b.size());
    for (int y = 0; y < b.rows; ++y)
      for (int x = 0; x < b.cols; ++x) m(y, x) = map[at(b(y, x))];
    out.push_back(m);
  }
  return out;
}

GbhHierarchy gbh_hierarchy(const DiscoveryVideo& video, const GbhParams& params) {
  check_video(video);
  check_params(params);
  const WorkingVideo work = make_working_video(video, params.downsample, params.smoothing_sigma);
  const std::vector<NodePair> pairs = video_graph_pairs(work, 1.5, params.temporal_radius);
  const int frame_nodes = work.width * work.height;
  auto lab = [&](int n) { return work.lab[at(n / frame_nodes)](n % frame_nodes / work.width, n % work.width); };

  // Level 0: FH on the voxel graph.
  std::vector<WeightedEdge> edges;
  edges.reserve(pairs.size());
  std::vector<std::pair<int, int>> node_pairs;
  node_pairs.reserve(pairs.size());
  for (const NodePair& p : pairs) {
    edges.push_back({p.a, p.b, cv::norm(lab(p.a) - lab(p.b))});
    node_pairs.emplace_back(p.a, p.b);
  }
  int count = 0;
  std::vector<int> id = felzenszwalb_merge(work.nodes(), std::move(edges), std::vector<double>(at(work.nodes()), 1.0),
                                           params.voxel_k, params.voxel_min_size, &count);

  LabelVideo low;
  for (int t = 0; t < work.frames; ++t) {
    cv::Mat1i m(work.height, work.width);
    for (int y = 0; y < work.height; ++y)
      for (int x = 0; x < work.width; ++x) m(y, x) = id[at(work.node(x, y, t))];
    low.push_back(m);
  }
  GbhHierarchy h;
  h.base = upsample_labels(video, work, low);
  std::vector<int> identity(at(count));
  for (int i = 0; i < count; ++i) identity[at(i)] = i;
  h.levels.push_back(identity);
  h.counts.push_back(count);

  // Region levels.
  RegionHistograms colour = lab_histograms(work.lab, low, count, params.colour_bins);
  RegionHistograms flow = flow_histograms(work.flow, low, count, params.flow_bins);
  std::vector<double> size(at(count), 0);
  for (int v : id) size[at(v)] += 1;
  const double mean_size = static_cast<double>(work.nodes()) / count;
  std::vector<std::pair<int, int>> adjacent = adjacency(node_pairs, id);
  node_pairs = {};
  for (int l = 1; l <= params.max_levels && count > 1; ++l) {
    std::vector<WeightedEdge> region_edges;
    region_edges.reserve(adjacent.size());
    for (const auto& [a, b] : adjacent) {
      auto hist = [](const RegionHistograms& r, int i) { return std::span<const float>(r.of(i), at(r.bins)); };
      const double dc = chi_squared_distance(hist(colour, a), hist(colour, b));
      const double df = chi_squared_distance(hist(flow, a), hist(flow, b));
      region_edges.push_back({a, b, 1.0 - (1.0 - dc) * (1.0 - df)});
    }
    const double k = params.region_k * std::pow(params.growth, l - 1) * mean_size;
    int next_count = 0;
    const std::vector<int> parent = felzenszwalb_merge(count, std::move(region_edges), size, k, 0, &next_count);
    if (next_count == count) continue;  // nothing merged at this k: try the next, larger one
    colour = pool(colour, parent, size, next_count);
    flow = pool(flow, parent, size, next_count);
    std::vector<double> next_size(at(next_count), 0);
    for (int r = 0; r < count; ++r) next_size[at(parent[at(r)])] += size[at(r)];
    adjacent = adjacency(adjacent, parent);
    std::vector<int> map(h.levels.back().size());
    for (std::size_t i = 0; i < map.size(); ++i) map[i] = parent[at(h.levels.back()[i])];
    h.levels.push_back(map);
    h.counts.push_back(next_count);
    size = std::move(next_size);
    count = next_count;
  }
  return h;
}

int gbh_output_level(const GbhHierarchy& hierarchy, const GbhParams& params) {
  if (hierarchy.size() == 0) throw std::invalid_argument("GBH: empty hierarchy");
  if (params.level >= 0) return std::min(params.level, hierarchy.size() - 1);
  int best = 0;
  double best_error = 1e300;
  for (int l = 0; l < hierarchy.size(); ++l) {
    const double e = std::abs(std::log(static_cast<double>(hierarchy.counts[at(l)]) / params.target_segments));
    if (e < best_error) {
      best_error = e;
      best = l;
    }
  }
  return best;
}

LabelVideo gbh_segment(const DiscoveryVideo& video, const GbhParams& params) {
  const GbhHierarchy h = gbh_hierarchy(video, params);
  return h.level(gbh_output_level(h, params));
}

LabelVideo gbh_discovery(const DiscoveryVideo& video) { return gbh_segment(video, {}); }

}  // namespace slamm::discovery
