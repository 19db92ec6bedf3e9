// A coloured triangle mesh on the host: what marching cubes produces and the glTF and PLY
// writers consume. Indexed (vertices shared between triangles), so that a closed surface is
// closed in the data too and normals can be averaged by readers.
#pragma once

#include <glm/ext/vector_uint4_sized.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace slamm {

struct Mesh {
  std::vector<glm::vec3> positions;    // metres, in the frame the producer documents
  std::vector<glm::u8vec4> colours;    // RGBA8 per vertex; empty, or one per position
  std::vector<std::uint32_t> indices;  // triangles, three per face, counter-clockwise seen
                                       // from the side the normal points to

  std::size_t vertex_count() const noexcept { return positions.size(); }
  std::size_t triangle_count() const noexcept { return indices.size() / 3; }
  bool empty() const noexcept { return indices.empty(); }
};

// Total area of the triangles in square metres, accumulated in double precision: a fine mesh
// has millions of tiny triangles, and a float sum would lose them against the total.
inline double surface_area(const Mesh& mesh) {
  double area = 0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::dvec3 a(mesh.positions[mesh.indices[t]]);
    const glm::dvec3 b(mesh.positions[mesh.indices[t + 1]]);
    const glm::dvec3 c(mesh.positions[mesh.indices[t + 2]]);
    area += 0.5 * glm::length(glm::cross(b - a, c - a));
  }
  return area;
}

}  // namespace slamm
