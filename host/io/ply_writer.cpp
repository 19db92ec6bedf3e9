#include "host/io/ply_writer.h"

#include <fmt/format.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/core/input_error.h"
#include "host/io/atomic_file.h"

namespace slamm::io {
namespace {

// The body is the in-memory bytes of floats and uint32s, which is only little-endian on a
// little-endian host; every platform slamm targets is one.
static_assert(std::endian::native == std::endian::little, "write_ply assumes a little-endian host");
static_assert(sizeof(glm::vec3) == 12 && sizeof(glm::u8vec4) == 4,
              "glm vectors are tightly packed");

std::string ply_header(const Mesh& mesh) {
  std::string header = "ply\nformat binary_little_endian 1.0\ncomment written by slamm\n";
  header += fmt::format("element vertex {}\n", mesh.positions.size());
  header += "property float x\nproperty float y\nproperty float z\n";
  if (!mesh.colours.empty()) {
    header +=
        "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  }
  header += fmt::format("element face {}\n", mesh.indices.size() / 3);
  header += "property list uchar uint vertex_indices\nend_header\n";
  return header;
}

// Appends the raw bytes of `value` to `out`.
template <class T>
void put(std::vector<char>& out, const T& value) {
  const std::size_t at = out.size();
  out.resize(at + sizeof(T));
  std::memcpy(out.data() + at, &value, sizeof(T));
}

}  // namespace

void write_ply(const std::filesystem::path& path, const Mesh& mesh) {
  if (mesh.indices.size() % 3 != 0) {
    throw std::invalid_argument(
        fmt::format("PLY: {} indices are not whole triangles", mesh.indices.size()));
  }
  if (!mesh.colours.empty() && mesh.colours.size() != mesh.positions.size()) {
    throw std::invalid_argument(
        fmt::format("PLY: {} colours for {} vertices", mesh.colours.size(), mesh.positions.size()));
  }
  for (const std::uint32_t i : mesh.indices) {
    if (i >= mesh.positions.size()) {
      throw std::invalid_argument(
          fmt::format("PLY: index {} with {} vertices", i, mesh.positions.size()));
    }
  }

  write_atomic(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "cannot open for writing");
    const std::string header = ply_header(mesh);
    out.write(header.data(), static_cast<std::streamsize>(header.size()));

    // Elements are packed into a block and written a block at a time: no padding may sit
    // between the fields, so structs cannot be written directly.
    constexpr std::size_t kBlock = 1 << 16;
    std::vector<char> block;
    block.reserve(kBlock + 64);
    const auto flush = [&] {
      out.write(block.data(), static_cast<std::streamsize>(block.size()));
      block.clear();
    };
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
      put(block, mesh.positions[v]);  // three tightly packed floats
      if (!mesh.colours.empty()) put(block, mesh.colours[v]);
      if (block.size() >= kBlock) flush();
    }
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
      put(block, std::uint8_t{3});
      put(block, mesh.indices[t]);
      put(block, mesh.indices[t + 1]);
      put(block, mesh.indices[t + 2]);
      if (block.size() >= kBlock) flush();
    }
    flush();
    out.flush();
    if (!out) throw InputError(path, "write failed (disk full?)");
  });
}

}  // namespace slamm::io
