// Mesh export: marching cubes against analytic spheres and every one of its 256 cube cases,
// and the glTF (checked by the Khronos validator) and PLY files written from the result.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "host/core/input_error.h"
#include "host/core/pose.h"
#include "host/core/tsdf_grid.h"
#include "host/io/gltf_writer.h"
#include "host/io/ply_writer.h"
#include "host/mesh/marching_cubes.h"
#include "host/mesh/marching_cubes_tables.h"
#include "host/mesh/mesh.h"
#include "tests/support/random.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

using test::TempDir;

// ---------------------------------------------------------------------------------------------
// Test inputs

Pose random_pose(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Vector6d twist;
  for (int i = 0; i < 6; ++i) twist[i] = u(rng);
  return exp_se3(twist);
}

// Voxel colour as a linear function of the position in the volume (one ramp per channel), so
// that a correctly interpolated vertex colour equals the ramp at the vertex.
glm::dvec4 colour_ramp(const Eigen::Vector3d& p_volume, double side) {
  const Eigen::Vector3d s = p_volume / side;
  return {255.0 * s.x(), 255.0 * s.y(), 255.0 * (1.0 - s.z()), 64.0 + 191.0 * s.x()};
}

std::uint32_t pack(const glm::dvec4& c) {
  std::uint32_t out = 0;
  for (int i = 0; i < 4; ++i) {
    const auto v = static_cast<std::uint32_t>(std::clamp(std::lround(c[i]), 0L, 255L));
    out |= v << (8 * i);
  }
  return out;
}

struct Sphere {
  TsdfGrid grid;
  Eigen::Vector3d centre_world;
  double radius = 0;
};

// A 1 m volume holding a sphere of `radius` whose centre is randomly offset from the volume's
// centre, under a random volume pose: tsdf = clamp((|p - c| - r) / mu), the exact signed
// distance truncated at mu = 3 voxels, which is more than the longest cut edge, so every
// crossing is interpolated between unclamped values.
Sphere make_sphere(std::mt19937& rng, int n, double radius = 0.3) {
  const double side = 1.0;
  const double voxel = side / n;
  Sphere s{TsdfGrid(n, voxel, 3 * voxel), {}, radius};
  std::uniform_real_distribution<double> offset(-0.1, 0.1);
  const Eigen::Vector3d centre(0.5 + offset(rng), 0.5 + offset(rng), 0.5 + offset(rng));
  s.grid.world_from_volume = random_pose(rng);
  s.centre_world = s.grid.world_from_volume * centre;
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const Eigen::Vector3d p =
            (Eigen::Vector3d(x, y, z) + Eigen::Vector3d::Constant(0.5)) * voxel;
        const std::size_t i = s.grid.index(x, y, z);
        s.grid.tsdf[i] = static_cast<float>(
            std::clamp(((p - centre).norm() - radius) / s.grid.truncation, -1.0, 1.0));
        s.grid.weight[i] = 1.0f;
        s.grid.rgba[i] = pack(colour_ramp(p, side));
      }
    }
  }
  return s;
}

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
        colour_ramp(volume_from_world * to_eigen(mesh.positions[v]), s.grid.side());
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

// ---------------------------------------------------------------------------------------------
// glTF

// Runs tests/tools/validate_gltf.mjs (the Khronos validator) in strict mode: any error or
// warning fails. Its report goes to the test's output.
int validate(const std::vector<std::filesystem::path>& files) {
  const std::string node = SLAMM_NODE;
  if (node.empty() || node.ends_with("NOTFOUND")) {
    ADD_FAILURE() << "Node.js was not found at configure time; run cmake/setup-debian.sh";
    return -1;
  }
  std::string command = fmt::format("'{}' '{}' --strict", node, SLAMM_VALIDATE_GLTF);
  for (const auto& f : files) command += fmt::format(" '{}'", f.string());
  std::fflush(stdout);
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<unsigned char> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::uint32_t u32(const std::vector<unsigned char>& bytes, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, bytes.data() + at, sizeof v);
  return v;
}

// The two chunks of a .glb, parsed independently of tinygltf.
struct Glb {
  nlohmann::json json;
  std::vector<unsigned char> bin;
};

Glb read_glb(const std::filesystem::path& path) {
  const auto bytes = read_bytes(path);
  Glb glb;
  EXPECT_GE(bytes.size(), 20u);
  if (bytes.size() < 20) return glb;
  EXPECT_EQ(std::string(bytes.begin(), bytes.begin() + 4), "glTF");
  EXPECT_EQ(u32(bytes, 4), 2u);
  EXPECT_EQ(u32(bytes, 8), bytes.size());
  const std::uint32_t json_length = u32(bytes, 12);
  EXPECT_EQ(u32(bytes, 16), 0x4E4F534Au);  // "JSON"
  glb.json = nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + json_length);
  const std::size_t bin_at = 20 + json_length;
  if (bin_at + 8 <= bytes.size()) {
    EXPECT_EQ(u32(bytes, bin_at + 4), 0x004E4942u);  // "BIN\0"
    const auto begin = bytes.begin() + static_cast<std::ptrdiff_t>(bin_at + 8);
    glb.bin.assign(begin, begin + u32(bytes, bin_at));
  }
  return glb;
}

// The bytes an accessor points at.
template <class T>
std::vector<T> accessor_data(const Glb& glb, int accessor_index) {
  const auto& accessor = glb.json["accessors"][static_cast<std::size_t>(accessor_index)];
  const auto& view = glb.json["bufferViews"][accessor["bufferView"].get<std::size_t>()];
  const std::size_t offset =
      view.value("byteOffset", std::size_t{0}) + accessor.value("byteOffset", std::size_t{0});
  std::vector<T> out(accessor["count"].get<std::size_t>());
  EXPECT_LE(offset + out.size() * sizeof(T), glb.bin.size());
  if (offset + out.size() * sizeof(T) <= glb.bin.size())
    std::memcpy(out.data(), glb.bin.data() + offset, out.size() * sizeof(T));
  return out;
}

std::vector<double> column_major(const Pose& pose) {
  std::vector<double> m;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) m.push_back(pose.matrix()(r, c));
  }
  return m;
}

TEST(GltfWriter, SphereMeshPassesTheValidatorAndRoundTrips) {
  std::mt19937 rng(test::fresh_seed());
  const Mesh mesh = marching_cubes(make_sphere(rng, 48).grid);
  ASSERT_FALSE(mesh.empty());
  TempDir dir;
  const auto path = dir.path() / "scene.glb";
  io::write_glb(path, mesh, "scene", 0);
  EXPECT_EQ(validate({path}), 0);

  const Glb glb = read_glb(path);
  ASSERT_EQ(glb.json["nodes"].size(), 1u);
  const auto& node = glb.json["nodes"][0];
  EXPECT_EQ(node["name"], "scene");
  EXPECT_EQ(node["extras"]["id"], 0);
  EXPECT_EQ(node["matrix"].get<std::vector<double>>(), column_major(Pose::Identity()));
  const auto& primitive = glb.json["meshes"][node["mesh"].get<std::size_t>()]["primitives"][0];
  EXPECT_EQ(primitive.value("mode", 4), 4);

  const int position_accessor = primitive["attributes"]["POSITION"];
  const auto positions = accessor_data<glm::vec3>(glb, position_accessor);
  ASSERT_EQ(positions.size(), mesh.positions.size());
  EXPECT_TRUE(std::equal(positions.begin(), positions.end(), mesh.positions.begin()));
  const auto& position = glb.json["accessors"][static_cast<std::size_t>(position_accessor)];
  EXPECT_EQ(position["componentType"], 5126);
  EXPECT_EQ(position["type"], "VEC3");
  ASSERT_EQ(position["min"].size(), 3u);
  for (int k = 0; k < 3; ++k) {
    float lo = positions[0][k], hi = positions[0][k];
    for (const auto& p : positions) lo = std::min(lo, p[k]), hi = std::max(hi, p[k]);
    EXPECT_EQ(position["min"][static_cast<std::size_t>(k)].get<float>(), lo);
    EXPECT_EQ(position["max"][static_cast<std::size_t>(k)].get<float>(), hi);
  }

  const int colour_accessor = primitive["attributes"]["COLOR_0"];
  const auto& colour = glb.json["accessors"][static_cast<std::size_t>(colour_accessor)];
  EXPECT_EQ(colour["componentType"], 5121);
  EXPECT_EQ(colour["type"], "VEC4");
  EXPECT_EQ(colour["normalized"], true);
  const auto colours = accessor_data<glm::u8vec4>(glb, colour_accessor);
  EXPECT_TRUE(std::equal(colours.begin(), colours.end(), mesh.colours.begin(), mesh.colours.end()));

  const int index_accessor = primitive["indices"];
  EXPECT_EQ(glb.json["accessors"][static_cast<std::size_t>(index_accessor)]["componentType"], 5125);
  EXPECT_EQ(accessor_data<std::uint32_t>(glb, index_accessor), mesh.indices);

  // The validator itself must be able to fail: a truncated file is rejected.
  auto bytes = read_bytes(path);
  bytes.resize(bytes.size() / 2);
  const auto broken = dir.path() / "broken.glb";
  std::ofstream(broken, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  EXPECT_EQ(validate({broken}), 1);
}

TEST(GltfWriter, EmptyMeshIsAValidFileWithAMeshlessNode) {
  TempDir dir;
  const auto path = dir.path() / "empty.glb";
  io::write_glb(path, Mesh{}, "nothing", 3);
  EXPECT_EQ(validate({path}), 0);
  const Glb glb = read_glb(path);
  ASSERT_EQ(glb.json["nodes"].size(), 1u);
  EXPECT_EQ(glb.json["nodes"][0]["name"], "nothing");
  EXPECT_EQ(glb.json["nodes"][0]["extras"]["id"], 3);
  EXPECT_FALSE(glb.json["nodes"][0].contains("mesh"));
  EXPECT_FALSE(glb.json.contains("buffers"));
  EXPECT_TRUE(glb.bin.empty());
}

TEST(GltfWriter, SeveralNodesCarryNamesIdsAndPoses) {
  std::mt19937 rng(test::fresh_seed());
  const Mesh scene = marching_cubes(make_sphere(rng, 32).grid);
  const Mesh object = marching_cubes(make_sphere(rng, 24, 0.2).grid);
  const Pose object_pose = random_pose(rng);
  const Mesh nothing;
  TempDir dir;
  const auto path = dir.path() / "objects.glb";
  io::write_glb(path, {{"scene", 0, Pose::Identity(), &scene},
                       {"object-7", 7, object_pose, &object},
                       {"object-9", 9, object_pose.inverse(), &nothing}});
  EXPECT_EQ(validate({path}), 0);

  const Glb glb = read_glb(path);
  ASSERT_EQ(glb.json["nodes"].size(), 3u);
  EXPECT_EQ(glb.json["scenes"][0]["nodes"], (std::vector<int>{0, 1, 2}));
  const auto& nodes = glb.json["nodes"];
  EXPECT_EQ(nodes[0]["name"], "scene");
  EXPECT_EQ(nodes[1]["name"], "object-7");
  EXPECT_EQ(nodes[1]["extras"]["id"], 7);
  EXPECT_EQ(nodes[2]["extras"]["id"], 9);
  EXPECT_FALSE(nodes[2].contains("mesh"));
  ASSERT_NE(nodes[0]["mesh"], nodes[1]["mesh"]);
  const auto matrix = nodes[1]["matrix"].get<std::vector<double>>();
  const auto expected = column_major(object_pose);
  ASSERT_EQ(matrix.size(), 16u);
  for (std::size_t k = 0; k < 16; ++k)
    EXPECT_NEAR(matrix[k], expected[k], 1e-12) << "matrix entry " << k;
  const int second =
      glb.json["meshes"][nodes[1]["mesh"].get<std::size_t>()]["primitives"][0]["indices"];
  EXPECT_EQ(accessor_data<std::uint32_t>(glb, second), object.indices);
}

TEST(GltfWriter, RejectsMalformedMeshesAndLeavesNoFile) {
  TempDir dir;
  Mesh bad;
  bad.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  bad.indices = {0, 1, 3};
  const auto path = dir.path() / "bad.glb";
  EXPECT_THROW(io::write_glb(path, bad), std::invalid_argument);
  bad.indices = {0, 1, 2};
  bad.colours = {{1, 2, 3, 4}};
  EXPECT_THROW(io::write_glb(path, bad), std::invalid_argument);
  EXPECT_THROW(io::write_ply(path, bad), std::invalid_argument);
  bad.colours.clear();
  Pose sheared = Pose::Identity();
  sheared.matrix()(0, 1) = 0.5;
  EXPECT_THROW(io::write_glb(path, {{"sheared", 1, sheared, &bad}}), std::invalid_argument);
  EXPECT_THROW(io::write_glb(dir.path() / "missing-folder" / "x.glb", bad), InputError);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path())) << "no partial or temporary file may remain";
}

// ---------------------------------------------------------------------------------------------
// PLY

struct PlyHeader {
  std::size_t vertices = 0, faces = 0, length = 0;
  std::vector<std::string> lines;
};

PlyHeader read_ply_header(const std::vector<unsigned char>& bytes) {
  PlyHeader header;
  const std::string text(bytes.begin(), bytes.end());
  const std::string end = "end_header\n";
  const auto at = text.find(end);
  if (at == std::string::npos) return header;
  header.length = at + end.size();
  std::istringstream in(text.substr(0, at));
  for (std::string line; std::getline(in, line);) {
    header.lines.push_back(line);
    std::istringstream words(line);
    std::string keyword, element;
    std::size_t count = 0;
    if (words >> keyword >> element >> count && keyword == "element") {
      (element == "vertex" ? header.vertices : header.faces) = count;
    }
  }
  return header;
}

TEST(PlyWriter, HeaderCountsAndSizeMatchTheMesh) {
  std::mt19937 rng(test::fresh_seed());
  const Mesh mesh = marching_cubes(make_sphere(rng, 32).grid);
  ASSERT_FALSE(mesh.empty());
  TempDir dir;
  const auto path = dir.path() / "sphere.ply";
  io::write_ply(path, mesh);
  const auto bytes = read_bytes(path);
  const PlyHeader header = read_ply_header(bytes);
  ASSERT_GE(header.lines.size(), 2u);
  EXPECT_EQ(header.lines[0], "ply");
  EXPECT_EQ(header.lines[1], "format binary_little_endian 1.0");
  EXPECT_EQ(header.vertices, mesh.positions.size());
  EXPECT_EQ(header.faces, mesh.triangle_count());
  for (const char* property : {"property float x", "property uchar red", "property uchar alpha",
                               "property list uchar uint vertex_indices"}) {
    EXPECT_NE(std::find(header.lines.begin(), header.lines.end(), property), header.lines.end())
        << property;
  }
  // 3 floats + 4 colour bytes per vertex, a count byte + 3 uints per face.
  ASSERT_EQ(bytes.size(), header.length + header.vertices * 16 + header.faces * 13);
  // The body is the mesh: the last vertex and the last face, read back.
  glm::vec3 last_position;
  std::memcpy(&last_position, bytes.data() + header.length + (header.vertices - 1) * 16, 12);
  EXPECT_EQ(last_position, mesh.positions.back());
  EXPECT_EQ(bytes[header.length + (header.vertices - 1) * 16 + 12], mesh.colours.back().r);
  const std::size_t last_face = header.length + header.vertices * 16 + (header.faces - 1) * 13;
  EXPECT_EQ(bytes[last_face], 3);
  EXPECT_EQ(u32(bytes, last_face + 1), mesh.indices[mesh.indices.size() - 3]);
  EXPECT_EQ(u32(bytes, last_face + 9), mesh.indices.back());

  // Without colours the colour properties are left out.
  Mesh plain = mesh;
  plain.colours.clear();
  io::write_ply(path, plain);
  const auto plain_bytes = read_bytes(path);
  const PlyHeader plain_header = read_ply_header(plain_bytes);
  EXPECT_EQ(std::find(plain_header.lines.begin(), plain_header.lines.end(), "property uchar red"),
            plain_header.lines.end());
  EXPECT_EQ(plain_bytes.size(),
            plain_header.length + plain_header.vertices * 12 + plain_header.faces * 13);

  io::write_ply(path, Mesh{});
  const auto empty = read_bytes(path);
  const PlyHeader empty_header = read_ply_header(empty);
  EXPECT_EQ(empty_header.vertices, 0u);
  EXPECT_EQ(empty_header.faces, 0u);
  EXPECT_EQ(empty.size(), empty_header.length);
}

}  // namespace
}  // namespace slamm
