// Disjoint sets with union by size and path halving: the merge structure of the graph
// segmentations (Felzenszwalb-Huttenlocher levels of GBH), of the superpixel clean-up and of
// mesh components.
#pragma once

#include <numeric>
#include <utility>
#include <vector>

namespace slamm {

class UnionFind {
 public:
  explicit UnionFind(int n) : parent_(static_cast<std::size_t>(n)), size_(static_cast<std::size_t>(n), 1) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }

  int find(int x) {
    while (parent_[idx(x)] != x) {
      parent_[idx(x)] = parent_[idx(parent_[idx(x)])];
      x = parent_[idx(x)];
    }
    return x;
  }

  // Joins the sets of a and b; returns the new root (or the common root when already joined).
  int unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a == b) return a;
    if (size_[idx(a)] < size_[idx(b)]) std::swap(a, b);
    parent_[idx(b)] = a;
    size_[idx(a)] += size_[idx(b)];
    return a;
  }

  int set_size(int x) { return size_[idx(find(x))]; }

  // Component id in [0, count) per element, numbered in order of first appearance, so the
  // result depends only on the partition and the element order.
  std::vector<int> compact_ids(int* count = nullptr) {
    std::vector<int> id_of_root(parent_.size(), -1), ids(parent_.size());
    int next = 0;
    for (std::size_t i = 0; i < parent_.size(); ++i) {
      const int r = find(static_cast<int>(i));
      if (id_of_root[idx(r)] < 0) id_of_root[idx(r)] = next++;
      ids[i] = id_of_root[idx(r)];
    }
    if (count) *count = next;
    return ids;
  }

 private:
  static std::size_t idx(int x) { return static_cast<std::size_t>(x); }
  std::vector<int> parent_;
  std::vector<int> size_;
};

}  // namespace slamm
