// The neighbourhoods of the spatio-temporal pixel graph (DESIGN.md section 5, D): spatial edges
// to every pixel within a radius in the same frame, temporal edges from (x, y, t) to the
// (2 tr + 1)^2 pixels around (x, y) + backward flow in frame t-1. D weighs them by affinity,
// GBH by colour distance; both enumerate them here.
#pragma once

#include <vector>

#include "host/discovery/working_video.h"

namespace slamm::discovery {

struct NodePair {
  int a = 0, b = 0;  // node ids (WorkingVideo::node); each unordered pair appears once
  float dx2 = 0;     // squared image distance; for temporal pairs from the flow's target point
};

// spatial_radius >= 1 (1: 4-neighbours, 1.5: 8-neighbours, 2: 12 neighbours) in working
// pixels; temporal_radius >= 0 (0: only the pixel nearest the flow's target).
std::vector<NodePair> video_graph_pairs(const WorkingVideo& video, double spatial_radius, int temporal_radius);

}  // namespace slamm::discovery
