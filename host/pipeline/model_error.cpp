#include "host/pipeline/model_error.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "robot/sim/shape_sdf.h"

namespace slamm {

std::optional<SurfaceError> surface_error(const Mesh& mesh, const Pose& sim_from_mesh, const sim::SceneObject& object,
                                          const Pose& T_world_object) {
  if (mesh.positions.empty()) return std::nullopt;
  std::vector<double> d;
  d.reserve(mesh.positions.size());
  for (const auto& v : mesh.positions) {
    const Eigen::Vector3d p = sim_from_mesh * Eigen::Vector3d(v.x, v.y, v.z);
    d.push_back(std::abs(sim::signed_distance(object, T_world_object, p)));
  }
  SurfaceError e;
  e.vertices = d.size();
  double sum = 0;
  for (const double x : d) sum += x;
  e.mean_mm = 1000 * sum / static_cast<double>(d.size());
  const auto k = static_cast<std::ptrdiff_t>(0.9 * static_cast<double>(d.size() - 1));
  std::nth_element(d.begin(), d.begin() + k, d.end());
  e.p90_mm = 1000 * d[static_cast<std::size_t>(k)];
  return e;
}

}  // namespace slamm
