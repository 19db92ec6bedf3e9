#include "host/discovery/felzenszwalb_merge.h"

#include <algorithm>
#include <stdexcept>

#include "host/core/union_find.h"

namespace slamm::discovery {

std::vector<int> felzenszwalb_merge(int nodes, std::vector<WeightedEdge> edges, const std::vector<double>& node_size,
                                    double k, double min_size, int* count) {
  if (node_size.size() != static_cast<std::size_t>(nodes))
    throw std::invalid_argument("felzenszwalb_merge: one size per node is needed");
  std::stable_sort(edges.begin(), edges.end(), [](const WeightedEdge& x, const WeightedEdge& y) { return x.w < y.w; });
  UnionFind sets(nodes);
  // Per root: summed size and internal difference Int (the largest MST edge inside).
  std::vector<double> size(node_size), internal(static_cast<std::size_t>(nodes), 0.0);
  auto at = [](int i) { return static_cast<std::size_t>(i); };
  for (const WeightedEdge& e : edges) {
    const int ra = sets.find(e.a), rb = sets.find(e.b);
    if (ra == rb) continue;
    const double ta = internal[at(ra)] + k / std::max(size[at(ra)], 1e-12);
    const double tb = internal[at(rb)] + k / std::max(size[at(rb)], 1e-12);
    if (e.w > std::min(ta, tb)) continue;
    const int r = sets.unite(ra, rb);
    size[at(r)] = size[at(ra)] + size[at(rb)];
    internal[at(r)] = std::max({internal[at(ra)], internal[at(rb)], e.w});
  }
  // Small components: the cheapest edge out of them first, as Felzenszwalb's reference code.
  if (min_size > 0) {
    for (const WeightedEdge& e : edges) {
      const int ra = sets.find(e.a), rb = sets.find(e.b);
      if (ra == rb || (size[at(ra)] >= min_size && size[at(rb)] >= min_size)) continue;
      const int r = sets.unite(ra, rb);
      size[at(r)] = size[at(ra)] + size[at(rb)];
      internal[at(r)] = std::max({internal[at(ra)], internal[at(rb)], e.w});
    }
  }
  return sets.compact_ids(count);
}

}  // namespace slamm::discovery
