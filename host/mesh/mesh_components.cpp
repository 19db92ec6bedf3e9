#include "host/mesh/mesh_components.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>

#include "host/core/union_find.h"

namespace slamm {

Mesh keep_large_components(const Mesh& mesh, double min_share) {
  if (mesh.empty()) return mesh;
  UnionFind sets(static_cast<int>(mesh.vertex_count()));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const auto a = static_cast<int>(mesh.indices[t]);
    sets.unite(a, static_cast<int>(mesh.indices[t + 1]));
    sets.unite(a, static_cast<int>(mesh.indices[t + 2]));
  }
  int count = 0;
  const std::vector<int> component = sets.compact_ids(&count);
  std::vector<std::size_t> triangles(static_cast<std::size_t>(count), 0);
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) ++triangles[static_cast<std::size_t>(component[mesh.indices[t]])];
  const std::size_t largest = *std::max_element(triangles.begin(), triangles.end());
  const auto kept = [&](std::uint32_t v) {
    return static_cast<double>(triangles[static_cast<std::size_t>(component[v])]) >= min_share * static_cast<double>(largest);
  };
  Mesh out;
  std::vector<std::uint32_t> index_of(mesh.vertex_count(), UINT32_MAX);
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    if (!kept(v)) continue;
    index_of[v] = static_cast<std::uint32_t>(out.positions.size());
    out.positions.push_back(mesh.positions[v]);
    if (!mesh.colours.empty()) out.colours.push_back(mesh.colours[v]);
  }
  for (const std::uint32_t i : mesh.indices) {
    if (kept(i)) out.indices.push_back(index_of[i]);
  }
  return out;
}

EdgeCount count_edges(const Mesh& mesh) {
  std::unordered_map<std::uint64_t, int> uses;
  uses.reserve(mesh.indices.size());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      std::uint64_t a = mesh.indices[t + static_cast<std::size_t>(e)];
      std::uint64_t b = mesh.indices[t + static_cast<std::size_t>((e + 1) % 3)];
      if (a > b) std::swap(a, b);
      ++uses[a << 32 | b];
    }
  }
  EdgeCount c;
  c.total = uses.size();
  for (const auto& [edge, n] : uses) c.open += n == 1;
  return c;
}

}  // namespace slamm
