#include "host/pipeline/model_box.h"

#include <stdexcept>

namespace slamm {

ModelBox model_box(const objects::ObjectModel& model, const Mesh& mesh) {
  if (mesh.empty()) throw std::invalid_argument("model_box: the model has no surface");
  const Pose& object_from_volume = model.volume().config().world_from_volume;
  const Pose volume_from_object = object_from_volume.inverse();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& v : mesh.positions) {
    const Eigen::Vector3d p = volume_from_object * Eigen::Vector3d(v.x, v.y, v.z);
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  ModelBox box;
  box.extents = hi - lo;
  box.world_from_box = model.world_from_object() * object_from_volume * Eigen::Translation3d((lo + hi) / 2);
  return box;
}

planning::ObjectEstimate model_estimate(const ModelBox& box, const std::string& name) {
  planning::ObjectEstimate e;
  e.name = name;
  e.T_world_object = box.world_from_box;
  e.extents = box.extents;
  return e;
}

}  // namespace slamm
