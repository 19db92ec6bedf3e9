// Marching cubes against analytic spheres and every one of its 256 cube cases.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "host/core/input_error.h"
#include "host/core/pose.h"
#include "host/core/tsdf_grid.h"
#include "host/mesh/marching_cubes.h"
#include "host/mesh/marching_cubes_tables.h"
#include "host/mesh/mesh.h"
#include "tests/support/random.h"
#include "tests/support/sphere_grid.h"

namespace slamm {
namespace {

using test::make_sphere;
using test::Sphere;
using test::random_pose;

// ---------------------------------------------------------------------------------------------
// Test inputs

Eigen::Vector3d to_eigen(const glm::vec3& v) { return {v.x, v.y, v.z}; }

// ---------------------------------------------------------------------------------------------
// Mesh checks

// Closed and consistently oriented: every directed edge a->b of a triangle occurs exactly once
// and its reverse b->a exactly once, so each undirected edge is shared by exactly two triangles
// that traverse it in opposite directions. Also rejects triangles that repeat a vertex.
::testing::AssertionResult closed_and_oriented(const Mesh& mesh) {
  std::unordered_map<std::uint64_t, int> directed;
  directed.reserve(mesh.indices.size());
  const auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const std::array<std::uint32_t, 3> v = {mesh.indices[t], mesh.indices[t + 1],
                                            mesh.indices[t + 2]};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      return ::testing::AssertionFailure() << "triangle " << t / 3 << " repeats a vertex";
    }
    for (std::size_t k = 0; k < 3; ++k) ++directed[key(v[k], v[(k + 1) % 3])];
  }
  std::size_t repeated = 0, unmatched = 0;
  for (const auto& [edge, count] : directed) {
    if (count != 1) ++repeated;
    const auto reverse = directed.find(key(static_cast<std::uint32_t>(edge & 0xffffffffu),
                                           static_cast<std::uint32_t>(edge >> 32)));
    if (reverse == directed.end() || reverse->second != 1) ++unmatched;
  }
  if (repeated != 0 || unmatched != 0) {
    return ::testing::AssertionFailure()
           << repeated << " directed edges used more than once, " << unmatched
           << " without exactly one opposite edge, of " << directed.size();
  }
  return ::testing::AssertionSuccess();
}

// Volume enclosed by a closed mesh (divergence theorem): positive when the normals point out.
double signed_volume(const Mesh& mesh) {
  double volume = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const glm::dvec3 a(mesh.positions[mesh.indices[t]]), b(mesh.positions[mesh.indices[t + 1]]),
        c(mesh.positions[mesh.indices[t + 2]]);
    volume += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return volume;
}

// ---------------------------------------------------------------------------------------------
// The case tables

TEST(MarchingCubesTables, EdgesAreThoseWhoseCornersDiffer) {
  for (unsigned cube = 0; cube < 256; ++cube) {
    unsigned expected = 0;
    for (std::size_t e = 0; e < 12; ++e) {
      const auto [a, b] = mc::kEdgeCorners[e];
      if (((cube >> a) & 1u) != ((cube >> b) & 1u)) expected |= 1u << e;
    }
    EXPECT_EQ(mc::kEdgeTable[cube], expected) << "case " << cube;
    unsigned used = 0;
    std::size_t t = 0;
    for (; t < 16 && mc::kTriangleTable[cube][t] >= 0; ++t)
      used |= 1u << mc::kTriangleTable[cube][t];
    EXPECT_EQ(t % 3, 0u) << "case " << cube;
    EXPECT_LE(t, 15u) << "case " << cube << ": no terminating -1";
    EXPECT_EQ(used, expected) << "case " << cube << ": triangles must use exactly the cut edges";
  }
}

// Every case on its own, in a 4^3 grid whose outer voxels are free space: the one cube of
// that case plus its 26 neighbours must give a closed, outward-oriented surface, which checks
// each table row's triangles and that neighbouring rows agree on their shared faces.
TEST(MarchingCubes, EveryCubeCaseGivesAClosedOutwardSurface) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<float> magnitude(0.05f, 1.0f);
  for (unsigned cube = 1; cube < 256; ++cube) {
    TsdfGrid grid(4, 0.1, 0.3);
    std::fill(grid.weight.begin(), grid.weight.end(), 1.0f);
    for (std::size_t c = 0; c < 8; ++c) {
      const auto& o = mc::kCornerOffset[c];
      const float sign = ((cube >> c) & 1u) ? -1.0f : 1.0f;
      grid.tsdf[grid.index(1 + o[0], 1 + o[1], 1 + o[2])] = sign * magnitude(rng);
    }
    const Mesh mesh = marching_cubes(grid);
    ASSERT_FALSE(mesh.empty()) << "case " << cube;
    EXPECT_TRUE(closed_and_oriented(mesh)) << "case " << cube;
    EXPECT_GT(signed_volume(mesh), 0.0) << "case " << cube;
  }
}

// Random noise is the hardest input: most cubes are ambiguous. The result must still be one
// watertight, outward-oriented surface around all the negative voxels.
TEST(MarchingCubes, RandomFieldGivesAClosedOutwardSurface) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  const int n = 24;
  TsdfGrid grid(n, 0.02, 0.06);
  grid.world_from_volume = random_pose(rng);
  std::fill(grid.weight.begin(), grid.weight.end(), 1.0f);
  for (int z = 1; z + 1 < n; ++z) {
    for (int y = 1; y + 1 < n; ++y) {
      for (int x = 1; x + 1 < n; ++x) grid.tsdf[grid.index(x, y, z)] = u(rng);
    }
  }
  const Mesh mesh = marching_cubes(grid);
  ASSERT_GT(mesh.triangle_count(), 1000u);
  EXPECT_TRUE(closed_and_oriented(mesh));
  EXPECT_GT(signed_volume(mesh), 0.0);
  EXPECT_EQ(mesh.colours.size(), mesh.positions.size());
}

// ---------------------------------------------------------------------------------------------
// Spheres

struct SphereCase {
  int n;
  // Relative error allowed in the surface area and the enclosed volume. Marching cubes on a
  // smooth surface converges at second order in h/r: vertices are O(h^2/r) off the surface and
  // triangle normals O(h/r) off its normal, which costs O((h/r)^2) of area. Over 200 random
  // centres and poses the area came out 0.085 % low at n = 64 (h/r = 1/19) and 0.021 % low at
  // n = 128 (h/r = 1/38) - a steady bias that quarters when h halves - and the volume 0.16 %
  // and 0.04 % low. The tolerances are 2.5 times the worst volume error, so the 1 % the export
  // needs at n = 128 is met tenfold, and a real regression (a lost or flipped triangle per
  // thousand) still fails.
  double tolerance;
};

void PrintTo(const SphereCase& c, std::ostream* out) {
  *out << "n = " << c.n << ", tolerance " << c.tolerance;
}

class SphereTest : public ::testing::TestWithParam<SphereCase> {};

TEST_P(SphereTest, MatchesTheAnalyticSphere) {
  const auto [n, tolerance] = GetParam();
  std::mt19937 rng(test::fresh_seed());
  const Sphere s = make_sphere(rng, n);
  const Mesh mesh = marching_cubes(s.grid);
  const double r = s.radius, h = s.grid.voxel_size;
  ASSERT_GT(mesh.triangle_count(), 100u);
  ASSERT_EQ(mesh.colours.size(), mesh.positions.size());

  const double area = surface_area(mesh), exact_area = 4 * std::numbers::pi * r * r;
  EXPECT_NEAR(area / exact_area - 1, 0.0, tolerance)
      << "area " << area << " m^2, exact " << exact_area;
  const double volume = signed_volume(mesh),
               exact_volume = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  EXPECT_NEAR(volume / exact_volume - 1, 0.0, tolerance) << "volume " << volume << " m^3";

  // Every vertex is the zero crossing of the linearly interpolated distance along its edge.
  // As the tsdf is an exact distance, a vertex's distance from the sphere is the interpolation
  // error of |p - c| - r, at most h^2/8 times its curvature bound 1/(r - h) - far inside the
  // half voxel any correct marching cubes must achieve. 1e-5 m covers float positions.
  const double bound = h * h / (8 * (r - h)) + 1e-5;
  ASSERT_LT(bound, 0.5 * h);
  double worst = 0;
  for (const glm::vec3& v : mesh.positions)
    worst = std::max(worst, std::abs((to_eigen(v) - s.centre_world).norm() - r));
  EXPECT_LT(worst, bound) << "worst vertex is " << worst / h << " voxels off the sphere";

  EXPECT_TRUE(closed_and_oriented(mesh));
  // A closed mesh has 3F/2 edges; V - E + F = 2 says it is one surface of genus 0.
  const auto vertices = static_cast<long>(mesh.positions.size());
  const auto faces = static_cast<long>(mesh.triangle_count());
  EXPECT_EQ(vertices - 3 * faces / 2 + faces, 2) << "Euler characteristic";

  // Normals point out of the sphere (from negative tsdf to positive), triangle by triangle.
  // Skipped: needles whose shortest edge is under 0.1 % of a voxel (under 0.25 % of the
  // triangles, measured) - where the surface passes close to a voxel centre two vertices almost
  // coincide, and the float rounding of world positions (~1e-7 m, ~1e-5 voxels) can then decide
  // the short edge's direction and so the normal's sign.
  std::size_t inward = 0, needles = 0, counted = 0;
  double cosine_sum = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3d a = to_eigen(mesh.positions[mesh.indices[t]]),
                          b = to_eigen(mesh.positions[mesh.indices[t + 1]]),
                          c = to_eigen(mesh.positions[mesh.indices[t + 2]]);
    if (std::min({(b - a).norm(), (c - b).norm(), (a - c).norm()}) < 1e-3 * h) {
      ++needles;
      continue;
    }
    ++counted;
    const double cosine =
        (b - a).cross(c - a).normalized().dot(((a + b + c) / 3 - s.centre_world).normalized());
    cosine_sum += cosine;
    if (cosine <= 0) ++inward;
  }
  EXPECT_EQ(inward, 0u) << "of " << counted << " triangles";
  EXPECT_LT(static_cast<double>(needles), 0.01 * static_cast<double>(mesh.triangle_count()));
  EXPECT_GT(cosine_sum / static_cast<double>(counted), 0.99);

  // Vertex colours are the voxel colours interpolated like the positions: with linear ramps
  // they equal the ramp at the vertex, up to the rounding of the voxels and of the result.
  const Pose volume_from_world = s.grid.world_from_volume.inverse();
  double worst_colour = 0;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::dvec4 expected =
        test::colour_ramp(volume_from_world * to_eigen(mesh.positions[v]), s.grid.side());
    for (int k = 0; k < 4; ++k)
      worst_colour = std::max(worst_colour, std::abs(mesh.colours[v][k] - expected[k]));
  }
  EXPECT_LE(worst_colour, 1.0 + 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Resolutions, SphereTest,
                         ::testing::Values(SphereCase{64, 0.004}, SphereCase{128, 0.001}),
                         [](const auto& param_info) {
                           return fmt::format("n{}", param_info.param.n);
                         });

TEST(MarchingCubes, UnobservedVoxelsProduceNoTriangles) {
  std::mt19937 rng(test::fresh_seed());
  Sphere s = make_sphere(rng, 64);
  const int n = s.grid.n;
  const double h = s.grid.voxel_size;
  // Half the volume (x < n/2) is less certain than min_weight; the cut runs through the sphere.
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) s.grid.weight[s.grid.index(x, y, z)] = x < n / 2 ? 0.5f : 2.0f;
    }
  }
  const Mesh full = marching_cubes(s.grid, 0.0f, 0.0f);
  EXPECT_TRUE(closed_and_oriented(full)) << "weights above min_weight count as observed";

  const Mesh half = marching_cubes(s.grid, 0.0f, 1.0f);
  ASSERT_FALSE(half.empty());
  const Pose volume_from_world = s.grid.world_from_volume.inverse();
  const double first_centre = (n / 2 + 0.5) * h;  // centre of the first trusted voxel column
  double lowest_x = 1e9;
  for (const glm::vec3& v : half.positions)
    lowest_x = std::min(lowest_x, (volume_from_world * to_eigen(v)).x());
  EXPECT_GE(lowest_x, first_centre - 1e-5) << "a vertex lies in a cube with an untrusted corner";
  // What remains is the sphere beyond that plane: a cap of area 2 pi r * height, less at most
  // one voxel's width of strip along the open rim.
  const Eigen::Vector3d centre = volume_from_world * s.centre_world;
  const double cap = 2 * std::numbers::pi * s.radius * (centre.x() + s.radius - first_centre);
  EXPECT_LT(surface_area(half), cap * 1.005);
  EXPECT_GT(surface_area(half), cap - 2 * std::numbers::pi * s.radius * h);

  std::fill(s.grid.weight.begin(), s.grid.weight.end(), 0.0f);
  EXPECT_TRUE(marching_cubes(s.grid).empty()) << "a never observed volume has no surface";
  EXPECT_TRUE(marching_cubes(s.grid).positions.empty());
}

// A volume pose with a reflection (det -1) would wind every triangle the wrong way round
// unless marching cubes corrects for it.
TEST(MarchingCubes, MirroredVolumePoseKeepsNormalsOutward) {
  std::mt19937 rng(test::fresh_seed());
  Sphere s = make_sphere(rng, 32);
  const Eigen::Vector3d centre_volume = s.grid.world_from_volume.inverse() * s.centre_world;
  s.grid.world_from_volume.linear() =
      s.grid.world_from_volume.linear() * Eigen::Vector3d(1, 1, -1).asDiagonal();
  s.centre_world = s.grid.world_from_volume * centre_volume;
  const Mesh mesh = marching_cubes(s.grid);
  EXPECT_TRUE(closed_and_oriented(mesh));
  EXPECT_NEAR(signed_volume(mesh) / (4.0 / 3.0 * std::numbers::pi * std::pow(s.radius, 3)), 1.0, 0.01);
}

TEST(MarchingCubes, RejectsInconsistentGrids) {
  TsdfGrid grid(8, 0.1, 0.3);
  grid.weight.pop_back();
  EXPECT_THROW(marching_cubes(grid), std::invalid_argument);
  TsdfGrid tiny(1, 0.1, 0.3);
  EXPECT_TRUE(marching_cubes(tiny).empty());
  TsdfGrid no_colour(8, 0.1, 0.3);
  no_colour.rgba.clear();
  std::fill(no_colour.weight.begin(), no_colour.weight.end(), 1.0f);
  no_colour.tsdf[no_colour.index(4, 4, 4)] = -1.0f;
  const Mesh mesh = marching_cubes(no_colour);
  EXPECT_EQ(mesh.triangle_count(), 8u) << "one negative voxel: a small octahedron";
  EXPECT_TRUE(mesh.colours.empty());
}

}  // namespace
}  // namespace slamm
