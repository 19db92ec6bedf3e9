// keep_large_components: speckle (small components) goes, sizeable parts stay, the kept
// triangles are the same triangles, and no vertex is left that no triangle uses.
#include <gtest/gtest.h>

#include <random>

#include "host/mesh/mesh_components.h"
#include "tests/support/random.h"

namespace slamm {
namespace {

// A closed octahedron-like strip of n triangles around a centre (a fan over a ring, closed).
void add_fan(Mesh& m, glm::vec3 centre, int n, std::uint8_t tag) {
  const auto first = static_cast<std::uint32_t>(m.positions.size());
  m.positions.push_back(centre);
  m.colours.push_back({tag, 0, 0, 255});
  for (int i = 0; i < n; ++i) {
    const float a = 6.2831853f * static_cast<float>(i) / static_cast<float>(n);
    m.positions.push_back(centre + 0.01f * glm::vec3(std::cos(a), std::sin(a), 0.0f));
    m.colours.push_back({tag, 0, 0, 255});
  }
  for (int i = 0; i < n; ++i) {
    m.indices.insert(m.indices.end(), {first, first + 1 + static_cast<std::uint32_t>(i),
                                       first + 1 + static_cast<std::uint32_t>((i + 1) % n)});
  }
}

TEST(MeshComponents, SpeckleGoesAndSizeablePartsStay) {
  std::mt19937 rng{test::fresh_seed()};
  const int body = 200 + static_cast<int>(rng() % 100), arm = 30 + static_cast<int>(rng() % 20);
  // Components in a random order: the body, two arms (>= 10 % of it), three crumbs (< 5 %).
  std::vector<std::pair<int, std::uint8_t>> parts{{body, 1}, {arm, 2}, {arm + 3, 3}, {3, 9}, {4, 9}, {8, 9}};
  std::shuffle(parts.begin(), parts.end(), rng);
  Mesh m;
  for (std::size_t i = 0; i < parts.size(); ++i) add_fan(m, glm::vec3(0.1f * static_cast<float>(i), 0, 0), parts[i].first, parts[i].second);
  const Mesh kept = keep_large_components(m, 0.05);
  EXPECT_EQ(kept.triangle_count(), static_cast<std::size_t>(body + 2 * arm + 3));
  ASSERT_EQ(kept.colours.size(), kept.positions.size());
  std::vector<int> used(kept.vertex_count(), 0);
  for (const auto i : kept.indices) {
    ASSERT_LT(i, kept.vertex_count());
    ++used[i];
    EXPECT_NE(kept.colours[i].x, 9) << "a crumb's vertex is kept";
  }
  for (const int u : used) EXPECT_GT(u, 0) << "a vertex no triangle uses";
  // Everything kept when nothing is small, and the empty mesh stays empty.
  EXPECT_EQ(keep_large_components(m, 0.0).triangle_count(), m.triangle_count());
  EXPECT_TRUE(keep_large_components(Mesh{}, 0.05).empty());
}

TEST(MeshComponents, AClosedSurfaceHasNoOpenEdgeAndAFanItsRim) {
  // A tetrahedron: 6 edges, each used twice. Without one face: the 3 edges of its rim are open.
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  EXPECT_EQ(count_edges(m).open, 0u);
  EXPECT_EQ(count_edges(m).total, 6u);
  m.indices.resize(9);
  EXPECT_EQ(count_edges(m).open, 3u);
  EXPECT_DOUBLE_EQ(count_edges(m).open_share(), 0.5);
  Mesh fan;
  add_fan(fan, glm::vec3(0), 12, 1);
  EXPECT_EQ(count_edges(fan).open, 12u);  // the ring
  EXPECT_EQ(count_edges(fan).total, 24u);
}

}  // namespace
}  // namespace slamm
