// Meshes as PLY (binary little-endian), the second export format, for point-cloud and mesh
// tools (CloudCompare, MeshLab, Open3D) that do not read glTF.
#pragma once

#include <filesystem>

#include "host/mesh/mesh.h"

namespace slamm::io {

// Vertices as float x y z plus uchar red green blue alpha (the colour properties are left out
// when the mesh has no colours), faces as a uchar count (always 3) and uint indices. Written
// atomically (io::write_atomic). Throws InputError when the file cannot be written and
// std::invalid_argument for a malformed mesh (index out of range, colour count differing from
// the vertex count).
void write_ply(const std::filesystem::path& path, const Mesh& mesh);

}  // namespace slamm::io
