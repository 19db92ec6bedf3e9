// A verified object's entry in report.json: its model exported (object_export.h) and described
// - the counts of its learning, its box, its pose - and, from a simulator, measured against the
// truth (model_error.h). The truth is for evaluation only: the run never reads it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "host/core/image.h"
#include "host/core/pose.h"
#include "host/discovery/candidates.h"
#include "host/discovery/video_segmentation.h"
#include "host/mesh/mesh.h"
#include "host/objects/object_learner.h"
#include "robot/sim/scene.h"

namespace slamm {

// The scene item that most of a candidate's pixels show in the simulator's instance masks of
// the discovery frames ("unknown" without masks: no simulator in-process).
std::string truth_of(const discovery::Candidate& c, const discovery::LabelVideo& labels,
                     const std::vector<Image<std::uint32_t>>& masks, const sim::Scene& scene);

// A model's mesh (in its own frame, posed at world_from_object) against the simulator's truth:
// surface_error_mm (+ p90), surface_coverage and tracked_surface_error_mm, as report.json has
// them; empty when `name_gt` is not a scene object. See learn_report for the arguments.
nlohmann::json truth_measures(const Mesh& mesh, const Pose& world_from_object, const std::string& name_gt,
                              const sim::Scene& scene, const std::vector<sim::Pose>& truth, const Pose& sim_from_slam);

// A verified object's learned model: exported, measured against the simulator's truth
// (sim_from_slam takes the run's world into the simulator's; `truth`: the objects' true poses
// at the last frame), described for report.json. Without a learner, or with an empty model,
// the entry says why (`failure`). `action`: "poke" or "grasp".
nlohmann::json learn_report(const std::filesystem::path& out, int id, const discovery::Candidate& candidate,
                            const std::string& name_gt, const objects::ObjectLearner* learner,
                            const std::string& failure, const cv::Mat3b& live, const sim::Scene& scene,
                            const std::vector<sim::Pose>& truth, const Pose& sim_from_slam, const char* action);

}  // namespace slamm
