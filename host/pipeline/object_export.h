// Writing what was learned of one verified object: OUT/objects/object_NN.glb (the mesh in the
// object's frame, the node posed at T_wi: the object where the run last saw it), .ply (the
// same mesh in world coordinates, PLY having no poses), two figures of the paper's kinds - the
// tracking mask over the live image and the Phong-shaded ray cast of the model - and the mesh
// seen from four sides (host/mesh/mesh_views.h).
#pragma once

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "host/mesh/mesh.h"
#include "host/objects/object_learner.h"

namespace slamm {

struct ObjectFiles {
  std::string glb;  // relative to OUT
  std::string ply;
};

ObjectFiles export_object(const std::filesystem::path& out, int id, const std::string& name,
                          const objects::ObjectLearner& learner, const Mesh& mesh, const cv::Mat3b& live_bgr);

// The mesh moved by `pose` (object frame to world).
Mesh transformed(const Mesh& mesh, const Pose& pose);

}  // namespace slamm
