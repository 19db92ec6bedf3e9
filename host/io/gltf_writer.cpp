#include "host/io/gltf_writer.h"

#include <fmt/format.h>
#include <glm/common.hpp>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

#include "host/core/input_error.h"
#include "host/io/atomic_file.h"

namespace slamm::io {
namespace {

constexpr int kArrayBuffer = 34962;         // bufferView.target of vertex attributes
constexpr int kElementArrayBuffer = 34963;  // bufferView.target of indices

void check_mesh(const GltfNode& node) {
  const Mesh& mesh = *node.mesh;
  const auto fail = [&](const std::string& problem) {
    throw std::invalid_argument(fmt::format("glTF node '{}': {}", node.name, problem));
  };
  if (mesh.indices.size() % 3 != 0)
    fail(fmt::format("{} indices are not whole triangles", mesh.indices.size()));
  if (!mesh.colours.empty() && mesh.colours.size() != mesh.positions.size()) {
    fail(fmt::format("{} colours for {} vertices", mesh.colours.size(), mesh.positions.size()));
  }
  for (const std::uint32_t i : mesh.indices) {
    if (i >= mesh.positions.size())
      fail(fmt::format("index {} with {} vertices", i, mesh.positions.size()));
  }
  for (const glm::vec3& p : mesh.positions) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      fail("non-finite vertex position");
  }
}

// Appends `bytes` to the single buffer as a new buffer view and returns its index. Every block
// written here is a whole number of 4-byte components, so views stay 4-byte aligned as the
// spec requires of vertex attributes.
int add_view(tinygltf::Model& model, const void* bytes, std::size_t size, int target) {
  std::vector<unsigned char>& data = model.buffers[0].data;
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = size;
  view.target = target;
  data.resize(data.size() + size);
  std::memcpy(data.data() + view.byteOffset, bytes, size);
  model.bufferViews.push_back(std::move(view));
  return static_cast<int>(model.bufferViews.size() - 1);
}

int add_accessor(tinygltf::Model& model, int view, int component_type, int type, std::size_t count,
                 bool normalized = false) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.byteOffset = 0;
  accessor.componentType = component_type;
  accessor.type = type;
  accessor.count = count;
  accessor.normalized = normalized;
  model.accessors.push_back(std::move(accessor));
  return static_cast<int>(model.accessors.size() - 1);
}

int add_mesh(tinygltf::Model& model, const GltfNode& node) {
  const Mesh& mesh = *node.mesh;
  if (model.buffers.empty()) model.buffers.emplace_back();

  tinygltf::Primitive primitive;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;

  const int positions =
      add_accessor(model,
                   add_view(model, mesh.positions.data(), mesh.positions.size() * sizeof(glm::vec3),
                            kArrayBuffer),
                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, mesh.positions.size());
  // The spec requires POSITION bounds; they are the float values themselves, so the
  // validator's recomputation matches them exactly.
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
  for (const glm::vec3& p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  model.accessors[static_cast<std::size_t>(positions)].minValues = {
      static_cast<double>(lo.x), static_cast<double>(lo.y), static_cast<double>(lo.z)};
  model.accessors[static_cast<std::size_t>(positions)].maxValues = {
      static_cast<double>(hi.x), static_cast<double>(hi.y), static_cast<double>(hi.z)};
  primitive.attributes["POSITION"] = positions;

  if (!mesh.colours.empty()) {
    primitive.attributes["COLOR_0"] =
        add_accessor(model,
                     add_view(model, mesh.colours.data(), mesh.colours.size() * sizeof(glm::u8vec4),
                              kArrayBuffer),
                     TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_TYPE_VEC4, mesh.colours.size(),
                     /*normalized=*/true);
  }
  primitive.indices =
      add_accessor(model,
                   add_view(model, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t),
                            kElementArrayBuffer),
                   TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, mesh.indices.size());

  tinygltf::Mesh out;
  out.name = node.name;
  out.primitives.push_back(std::move(primitive));
  model.meshes.push_back(std::move(out));
  return static_cast<int>(model.meshes.size() - 1);
}

tinygltf::Model build_model(const std::vector<GltfNode>& nodes) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "slamm";
  tinygltf::Scene scene;
  scene.name = "slamm";
  std::map<const Mesh*, int> mesh_index;  // nodes that share a Mesh share its glTF mesh
  for (const GltfNode& node : nodes) {
    const std::string problem = rigidity_problem(node.world_from_object.matrix());
    if (!problem.empty())
      throw std::invalid_argument(fmt::format("glTF node '{}': {}", node.name, problem));

    tinygltf::Node out;
    out.name = node.name;
    // Re-orthonormalised so that rounding never makes the matrix non-decomposable into
    // translation, rotation and scale, which the validator reports as an error.
    const Eigen::Matrix4d m = orthonormalized(node.world_from_object.matrix()).matrix();
    out.matrix.reserve(16);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) out.matrix.push_back(m(r, c));  // glTF matrices are column-major
    }
    tinygltf::Value::Object extras;
    extras["id"] = tinygltf::Value(node.id);
    out.extras = tinygltf::Value(std::move(extras));

    if (node.mesh != nullptr && !node.mesh->empty()) {
      auto found = mesh_index.find(node.mesh);
      if (found == mesh_index.end()) {
        check_mesh(node);
        found = mesh_index.emplace(node.mesh, add_mesh(model, node)).first;
      }
      out.mesh = found->second;
    }
    model.nodes.push_back(std::move(out));
    scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  model.scenes.push_back(std::move(scene));
  model.defaultScene = 0;
  // GLB chunk lengths are 32-bit.
  if (!model.buffers.empty() &&
      model.buffers[0].data.size() > std::numeric_limits<std::uint32_t>::max() - 1024u) {
    throw std::invalid_argument(
        fmt::format("glTF: {} bytes of mesh data do not fit a .glb", model.buffers[0].data.size()));
  }
  return model;
}

}  // namespace

void write_glb(const std::filesystem::path& path, const std::vector<GltfNode>& nodes) {
  const tinygltf::Model model = build_model(nodes);
  write_atomic(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "cannot open for writing");
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/true)) {
      throw InputError(path, "tinygltf could not serialise the model");
    }
    out.flush();
    if (!out) throw InputError(path, "write failed (disk full?)");
  });
}

void write_glb(const std::filesystem::path& path, const Mesh& mesh, const std::string& name,
               int id) {
  write_glb(path, {GltfNode{name, id, Pose::Identity(), &mesh}});
}

}  // namespace slamm::io
