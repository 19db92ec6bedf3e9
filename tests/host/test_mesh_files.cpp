// The glTF (checked by the Khronos validator) and PLY files written from marching cubes of an
// analytic sphere.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "host/core/input_error.h"
#include "host/core/pose.h"
#include "host/io/gltf_writer.h"
#include "host/io/ply_writer.h"
#include "host/mesh/marching_cubes.h"
#include "host/mesh/mesh.h"
#include "tests/support/random.h"
#include "tests/support/sphere_grid.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

using test::make_sphere;
using test::random_pose;
using test::TempDir;

// ---------------------------------------------------------------------------------------------
// Test inputs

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
