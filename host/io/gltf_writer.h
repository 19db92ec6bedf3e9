// Meshes as glTF 2.0 binary (.glb), the export format of scenes and learned objects
// (DESIGN.md section 5, "Export"). Files pass the Khronos glTF validator with no errors.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "host/core/pose.h"
#include "host/mesh/mesh.h"

namespace slamm::io {

// One node of the exported scene: a name, an integer id (written as the node's extras
// {"id": id}, which is how readers tell objects apart), the node's pose as its 4x4 `matrix`
// (an object's pose in the world; identity for the scene) and the mesh, in the node's frame.
// A null or empty mesh (no triangles) gives a node without a mesh: it still carries the pose.
struct GltfNode {
  std::string name;
  int id = 0;
  Pose world_from_object = Pose::Identity();
  const Mesh* mesh = nullptr;
};

// Writes every node as a root of one scene, meshes packed into the file's single binary
// buffer: POSITION (float VEC3, with the min/max the spec requires), COLOR_0 (normalised
// unsigned-byte VEC4, when the mesh has colours) and unsigned-int triangle indices.
// Written atomically (io::write_atomic). Throws InputError when the file cannot be written and
// std::invalid_argument for a malformed mesh (index out of range, colour count differing from
// the vertex count, non-finite position, pose that is not rigid) or a buffer over 4 GiB.
void write_glb(const std::filesystem::path& path, const std::vector<GltfNode>& nodes);

// One mesh as one node with an identity pose.
void write_glb(const std::filesystem::path& path, const Mesh& mesh,
               const std::string& name = "scene", int id = 0);

}  // namespace slamm::io
