// A discovered candidate C'_i as the robot and motion verification use it: an oriented box
// standing on the support plane. Discovery measures the visible points (centroid, extents along
// the plane's axes, height of the top); the box runs from the plane up to that top, so that a
// grasp or poke aims at the object's middle, not at the middle of its visible face.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "host/discovery/candidates.h"
#include "host/discovery/support_plane.h"
#include "host/verify/candidate_footprint.h"
#include "robot/planning/planning_scene.h"

namespace slamm {

OrientedBox candidate_box(const discovery::Candidate& candidate, const discovery::SupportPlane& plane);

// The box as the planner's object estimate, named `name` (kind unknown: a box).
planning::ObjectEstimate candidate_estimate(const discovery::Candidate& candidate,
                                            const discovery::SupportPlane& plane, const std::string& name);

// The candidates that are distinct objects, as indices into `boxes`, largest (pixel_count) first
// among duplicates: a spatio-temporal segmentation may give one object two labels in different
// frames (its segment broke where the view changed), and then two candidates sit in one place.
// Two boxes are one object when their centres lie closer than half the smaller box's footprint
// (the smaller of its two horizontal extents).
std::vector<std::size_t> distinct_candidates(const std::vector<OrientedBox>& boxes,
                                             const std::vector<std::size_t>& pixel_counts);

}  // namespace slamm
