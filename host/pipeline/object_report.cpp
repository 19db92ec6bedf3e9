#include "host/pipeline/object_report.h"

#include <map>

#include "host/mesh/mesh_components.h"
#include "host/pipeline/model_box.h"
#include "host/pipeline/model_error.h"
#include "host/pipeline/object_export.h"
#include "host/sim/render_world.h"

namespace slamm {
namespace {

nlohmann::json matrix_json(const Pose& pose) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({pose(r, 0), pose(r, 1), pose(r, 2), pose(r, 3)});
  return rows;
}

}  // namespace

std::string truth_of(const discovery::Candidate& c, const discovery::LabelVideo& labels,
                     const std::vector<Image<std::uint32_t>>& masks, const sim::Scene& scene) {
  if (masks.empty()) return "unknown";  // no simulator in-process: no truth
  std::map<std::uint32_t, std::size_t> votes;
  for (std::size_t t = 0; t < labels.size(); ++t) {
    for (int y = 0; y < labels[t].rows; ++y) {
      for (int x = 0; x < labels[t].cols; ++x) {
        if (labels[t](y, x) == c.label) ++votes[masks[t].at(x, y)];
      }
    }
  }
  std::uint32_t best = 0;
  std::size_t most = 0;
  for (const auto& [id, n] : votes) {
    if (n > most) best = id, most = n;
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (best == object_mask_id(i)) return scene.objects[i].name;
  }
  for (std::size_t d = 0; d < scene.decals.size(); ++d) {
    if (best == decal_mask_id(d)) return scene.decals[d].name;
  }
  return best >= robot_mask_id(0) ? "robot" : "background";
}

nlohmann::json truth_measures(const Mesh& mesh, const Pose& world_from_object, const std::string& name_gt,
                              const sim::Scene& scene, const std::vector<sim::Pose>& truth, const Pose& sim_from_slam) {
  nlohmann::json j = nlohmann::json::object();
  // Two measures against the truth. The shape: the model in its own frame, which is the world
  // when the exploration saw the object at its initial pose. The tracking: the model at its
  // last T_wi against the object where it then truly was (large when the object was lost).
  for (std::size_t o = 0; o < scene.objects.size() && o < truth.size(); ++o) {
    if (scene.objects[o].name != name_gt) continue;
    if (const auto e = surface_error(mesh, sim_from_slam, scene.objects[o], scene.objects[o].T_world_object)) {
      j["surface_error_mm"] = e->mean_mm;
      j["surface_error_p90_mm"] = e->p90_mm;
      const SurfaceCoverage c = surface_coverage(mesh, sim_from_slam, scene.objects[o], scene.objects[o].T_world_object);
      j["surface_coverage"] = {{"all", c.all},
                               {"least_side", c.least_side()},
                               {"sides_east_north_west_south", c.sides},
                               {"top", c.top},
                               {"bottom", c.bottom}};
    }
    if (const auto e = surface_error(mesh, sim_from_slam * world_from_object, scene.objects[o], truth[o])) {
      j["tracked_surface_error_mm"] = e->mean_mm;
    }
  }
  return j;
}

nlohmann::json learn_report(const std::filesystem::path& out, int id, const discovery::Candidate& candidate,
                            const std::string& name_gt, const objects::ObjectLearner* learner,
                            const std::string& failure, const cv::Mat3b& live, const sim::Scene& scene,
                            const std::vector<sim::Pose>& truth, const Pose& sim_from_slam, const char* action) {
  nlohmann::json j{{"id", id}, {"candidate", candidate.id}, {"name_gt", name_gt}, {"verified", true}, {"action", action}};
  const Mesh mesh = learner ? learner->model().mesh() : Mesh{};
  if (mesh.empty()) {
    j["learned"] = false;
    j["failure"] = learner ? "the model has no surface" : failure;
    return j;
  }
  const objects::ObjectModel& model = learner->model();
  // Extents along the model volume's axes (the discovered box's).
  const Eigen::Vector3d extents = model_box(model, mesh).extents;
  const ObjectFiles files = export_object(out, id, name_gt, *learner, mesh, live);
  j["learned"] = true;
  j["frames_tracked"] = learner->frames_tracked();
  j["frames_lost"] = learner->frames_lost();
  j["frames_contour_aligned"] = learner->frames_contour_aligned();  // on the table: E's pose slid onto the outline
  j["frames_at_hand"] = learner->frames_at_guess();  // carried frames at the hand's pose: E failed or strayed
  j["lost_reasons"] = learner->lost_reasons();
  j["reacquisitions"] = learner->reacquisitions();
  j["frames_fused"] = model.frames_fused();
  j["extents_m"] = {extents.x(), extents.y(), extents.z()};
  j["pose_world"] = matrix_json(model.world_from_object());
  j["file"] = files.glb;
  j["ply"] = files.ply;
  j["vertices"] = mesh.vertex_count();
  // How open the mesh is. Not yet a test of closedness: every model has 2-5 % open edges
  // from the mesh's weight threshold, seen from every side or not (session 7's note).
  const EdgeCount edges = count_edges(mesh);
  j["open_edges"] = edges.open;
  j["open_edge_share"] = edges.open_share();
  j.update(truth_measures(mesh, model.world_from_object(), name_gt, scene, truth, sim_from_slam));
  return j;
}

}  // namespace slamm
