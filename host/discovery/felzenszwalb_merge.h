// The Felzenszwalb-Huttenlocher (2004) merge criterion on an arbitrary weighted graph. GBH
// (Grundmann et al. 2010) applies it twice: to the pixel graph of the video volume, and then
// level by level to region graphs whose nodes are the previous level's segments.
#pragma once

#include <vector>

namespace slamm::discovery {

struct WeightedEdge {
  int a = 0, b = 0;
  double w = 0;  // dissimilarity: lower merges first
};

// Visits the edges by increasing weight and joins the components of a and b when
// w <= min(Int(A) + k/|A|, Int(B) + k/|B|), Int = largest weight inside a component's spanning
// tree so far and |.| = the summed node sizes; then joins any component smaller than min_size
// with a neighbour along its cheapest remaining edge. Returns a component id in [0, count) per
// node (numbered by first node). Ties are broken by edge order, so the result is deterministic.
std::vector<int> felzenszwalb_merge(int nodes, std::vector<WeightedEdge> edges, const std::vector<double>& node_size,
                                    double k, double min_size, int* count = nullptr);

}  // namespace slamm::discovery
