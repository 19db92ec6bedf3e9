#include "host/pipeline/discovery_report.h"

#include <algorithm>

namespace slamm {
namespace {

nlohmann::json vec_json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

}  // namespace

nlohmann::json candidate_json(const discovery::Candidate& c, const std::vector<std::string>& frame_ids) {
  nlohmann::json frames = nlohmann::json::object();
  for (const auto& [t, contours] : c.contours) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& contour : contours) {
      nlohmann::json points = nlohmann::json::array();
      for (const cv::Point& p : contour) points.push_back({p.x, p.y});
      list.push_back(std::move(points));
    }
    frames[frame_ids.at(t)] = std::move(list);
  }
  return {{"id", c.id},
          {"label", c.label},
          {"frames", std::move(frames)},
          {"centroid_world", vec_json(c.centroid_world)},
          {"extents_m", vec_json(c.extents_m)},
          {"axes_world", {vec_json(c.axes_world.col(0)), vec_json(c.axes_world.col(1)), vec_json(c.axes_world.col(2))}},
          {"height_m", c.height_m},
          {"pixel_count", c.pixel_count}};
}

nlohmann::json plane_json(const discovery::SupportPlane& plane) {
  return {{"normal", vec_json(plane.normal)}, {"offset_m", plane.offset}, {"inlier_fraction", plane.inlier_fraction}};
}

nlohmann::json pr_json(const discovery::VideoPr& pr) {
  nlohmann::json j;
  for (const char* key : {"precision", "recall", "f1", "called_px", "matched_px", "truth_px"})
    j[key] = nlohmann::json::array();
  for (const discovery::FramePr& f : pr.frames) {
    j["precision"].push_back(f.precision);
    j["recall"].push_back(f.recall);
    j["f1"].push_back(f.f1);
    j["called_px"].push_back(f.called);
    j["matched_px"].push_back(f.matched);
    j["truth_px"].push_back(f.truth);
  }
  j["precision_mean"] = pr.precision_mean;
  j["recall_mean"] = pr.recall_mean;
  j["f1_mean"] = pr.f1_mean;
  return j;
}

nlohmann::json items_json(const std::vector<discovery::ItemCoverage>& items) {
  nlohmann::json j = nlohmann::json::array();
  for (const discovery::ItemCoverage& c : items)
    j.push_back({{"id", c.id}, {"truth_px", c.truth}, {"matched_px", c.matched}, {"recall", c.recall}});
  return j;
}

nlohmann::json purity_json(const std::vector<discovery::SegmentPurity>& segments,
                           const std::vector<discovery::Candidate>& candidates) {
  nlohmann::json j = nlohmann::json::array();
  for (const discovery::Candidate& c : candidates) {
    const auto s = std::find_if(segments.begin(), segments.end(),
                                [&](const discovery::SegmentPurity& p) { return p.label == c.label; });
    const discovery::SegmentPurity p = s != segments.end() ? *s : discovery::SegmentPurity{c.label};
    j.push_back({{"candidate", c.id},
                 {"label", c.label},
                 {"pixels", p.pixels},
                 {"background_px", p.background},
                 {"background_fraction", p.background_fraction()},
                 {"item", p.item},
                 {"item_px", p.item_pixels}});
  }
  return j;
}

}  // namespace slamm
