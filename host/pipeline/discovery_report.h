// The JSON of `slamm discover`'s outputs: candidates (what the robot reads) and metrics.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "host/discovery/candidates.h"
#include "host/discovery/pixel_pr.h"
#include "host/discovery/support_plane.h"

namespace slamm {

// {id, label, frames: {"<frame id>": [contour: [[x, y], ...], ...]}, centroid_world [x, y, z],
//  extents_m [major, minor, height], axes_world [[major], [minor], [normal]], height_m, pixel_count}
nlohmann::json candidate_json(const discovery::Candidate& c, const std::vector<std::string>& frame_ids);

// {normal, offset_m, inlier_fraction}
nlohmann::json plane_json(const discovery::SupportPlane& plane);

// {precision: [per frame], recall, f1, called_px, matched_px, truth_px, precision_mean,
//  recall_mean, f1_mean}
nlohmann::json pr_json(const discovery::VideoPr& pr);

// [{id, truth_px, matched_px, recall}, ...] per scene item.
nlohmann::json items_json(const std::vector<discovery::ItemCoverage>& items);

// [{candidate, label, pixels, background_px, background_fraction, item, item_px}, ...] per
// candidate (its segment's pixels over the video; item 0: on no scene item).
nlohmann::json purity_json(const std::vector<discovery::SegmentPurity>& segments,
                           const std::vector<discovery::Candidate>& candidates);

}  // namespace slamm
