#include "host/discovery/spectral_superpixels.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "host/discovery/kmeans.h"
#include "host/discovery/label_upsampling.h"
#include "host/discovery/nystrom.h"
#include "host/core/union_find.h"
#include "host/discovery/video_graph.h"
#include "host/discovery/working_video.h"

namespace slamm::discovery {
namespace {

class Stopwatch {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

void check_params(const SpectralParams& p) {
  if (p.downsample < 1 || p.spatial_radius < 1 || p.temporal_radius < 0 || !(p.sigma_colour > 0) ||
      !(p.sigma_position > 0) || !(p.sigma_depth > 0) || !(p.eigen_tolerance > 0) || p.eigenvectors < 1 || p.superpixels < 1 ||
      p.min_superpixel_size < 0 || p.kmeans_iterations < 0 || !(p.min_link_affinity >= 0 && p.min_link_affinity <= 1))
    throw std::invalid_argument("spectral superpixels: parameters out of range");
}

AffinityGraph affinities(const WorkingVideo& w, const std::vector<NodePair>& pairs, const SpectralParams& p) {
  const double ic = 1.0 / (p.sigma_colour * p.sigma_colour), ix = 1.0 / (p.sigma_position * p.sigma_position);
  const double id = 1.0 / (p.sigma_depth * p.sigma_depth);
  const int frame_nodes = w.width * w.height;
  auto lab = [&](int n) { return w.lab[static_cast<std::size_t>(n / frame_nodes)](n % frame_nodes / w.width, n % w.width); };
  auto depth = [&](int n) { return w.depth[static_cast<std::size_t>(n / frame_nodes)](n % frame_nodes / w.width, n % w.width); };
  AffinityGraph g;
  g.nodes = w.nodes();
  // No self-loops: with W_ii = 1 a pixel whose neighbours all differ from it (a mixed pixel on
  // an object's outline, a speck of noise) is nearly its own component with eigenvalue ~1, and
  // such pixels took most of the top-k eigenvectors on the simulator's table-top, leaving one
  // giant cluster for table, floor and objects. Without them an outlier's eigenvalue is small.
  g.self_affinity = 0.0;
  g.edges.reserve(pairs.size());
  for (const NodePair& e : pairs) {
    const cv::Vec3f dc = lab(e.a) - lab(e.b);
    double energy = double{dc.dot(dc)} * ic + double{e.dx2} * ix;
    const double za = depth(e.a), zb = depth(e.b);
    if (za > 0 && zb > 0) {
      const double rel = (za - zb) / (0.5 * (za + zb));
      energy += rel * rel * id;
    }
    // Affinities below e^-20 carry no weight next to the neighbours' O(1) ones: left out.
    if (energy < 20) g.edges.push_back({e.a, e.b, std::exp(-energy)});
  }
  return g;
}

// k-means clusters are not connected in general (two far apart patches of one colour may share
// an embedding cluster): split them into connected pieces along the graph's edges of at least
// min_link affinity, then join pieces below the minimum size to the neighbour they have the
// strongest affinity with. The threshold matters along slanted edges: there the downsampled
// pixels mix the two sides in proportions that change a little from one pixel to the next, a
// chain of similar neighbours from one side to the other (white sheet to brown table) that
// keeps the embedding smooth across the edge, and a cluster that straddles it stays connected.
std::vector<int> connected_superpixels(const AffinityGraph& g, const std::vector<int>& cluster, int min_size,
                                       double min_link, int* count) {
  UnionFind sets(g.nodes);
  auto at = [](int i) { return static_cast<std::size_t>(i); };
  for (const AffinityEdge& e : g.edges)
    if (cluster[at(e.a)] == cluster[at(e.b)] && e.w >= min_link) sets.unite(e.a, e.b);
  if (min_size > 0) {
    // Only edges touching a small piece can join anything; pieces only grow, so one pass over
    // them by decreasing affinity suffices.
    std::vector<AffinityEdge> order;
    for (const AffinityEdge& e : g.edges)
      if (sets.find(e.a) != sets.find(e.b) && (sets.set_size(e.a) < min_size || sets.set_size(e.b) < min_size))
        order.push_back(e);
    std::stable_sort(order.begin(), order.end(), [](const AffinityEdge& x, const AffinityEdge& y) { return x.w > y.w; });
    for (const AffinityEdge& e : order)
      if (sets.find(e.a) != sets.find(e.b) && (sets.set_size(e.a) < min_size || sets.set_size(e.b) < min_size))
        sets.unite(e.a, e.b);
  }
  return sets.compact_ids(count);
}

}  // namespace

LabelVideo spectral_superpixels(const DiscoveryVideo& video, const SpectralParams& params, SpectralTimings* timings) {
  check_video(video);
  check_params(params);
  SpectralTimings local;
  SpectralTimings& time = timings ? *timings : local;
  Stopwatch clock;

  const WorkingVideo work = make_working_video(video, params.downsample);
  time.flow = clock.lap();

  const AffinityGraph graph =
      affinities(work, video_graph_pairs(work, params.spatial_radius, params.temporal_radius), params);
  time.affinities = clock.lap();

  const int k = std::min(params.eigenvectors, graph.nodes - 1);
  NystromParams np;
  np.eigenvectors = k;
  np.sample_ratio = params.sample_ratio;
  np.seed = params.seed;
  np.tolerance = params.eigen_tolerance;
  const SpectralEmbedding embedding = nystrom_eigenvectors(graph, np);
  time.eigen = clock.lap();

  // Row-normalised embedding (Ng, Jordan & Weiss): each pixel a point on the unit sphere.
  Eigen::MatrixXf points = embedding.vectors.cast<float>();
  for (Eigen::Index i = 0; i < points.rows(); ++i) {
    const float n = points.row(i).norm();
    if (n > 0) points.row(i) /= n;
  }
  KMeansParams kp;
  kp.clusters = std::min(params.superpixels, graph.nodes);
  kp.iterations = params.kmeans_iterations;
  kp.seed = params.seed;
  const std::vector<int> cluster = kmeans(points, kp).labels;
  time.kmeans = clock.lap();

  int count = 0;
  const std::vector<int> ids = connected_superpixels(graph, cluster, params.min_superpixel_size, params.min_link_affinity, &count);
  LabelVideo low;
  for (int t = 0; t < work.frames; ++t) {
    cv::Mat1i m(work.height, work.width);
    for (int y = 0; y < work.height; ++y)
      for (int x = 0; x < work.width; ++x) m(y, x) = ids[static_cast<std::size_t>(work.node(x, y, t))];
    low.push_back(m);
  }
  LabelVideo full = upsample_labels(video, work, low);  // keeps every id: still compact
  time.labelling = clock.lap();
  return full;
}

LabelVideo spectral_segments(const DiscoveryVideo& video, const SpectralParams& params, const MergeParams& merge,
                             SpectralTimings* timings) {
  LabelVideo superpixels = spectral_superpixels(video, params, timings);
  const auto start = std::chrono::steady_clock::now();
  LabelVideo merged = merge_superpixels(video, superpixels, merge);
  if (timings) timings->merge = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return merged;
}

LabelVideo spectral_discovery(const DiscoveryVideo& video) { return spectral_segments(video, {}, {}); }

}  // namespace slamm::discovery
