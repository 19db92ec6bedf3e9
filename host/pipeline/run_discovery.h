// D inside a run (`slamm run`, on the simulated robot or a recorded sequence): the support plane
// of the K exploration frames, spectral segments over them, the candidates those give, and their
// boxes, near-duplicates merged (distinct_candidates). One place for both runs.
#pragma once

#include <cstddef>
#include <vector>

#include "host/core/pose.h"
#include "host/discovery/candidates.h"
#include "host/discovery/support_plane.h"
#include "host/discovery/video_segmentation.h"
#include "host/pipeline/candidate_box.h"

namespace slamm {

struct RunDiscovery {
  discovery::SupportPlane plane;
  discovery::LabelVideo labels;
  std::vector<discovery::Candidate> candidates;
  std::vector<OrientedBox> boxes;  // per candidate
  std::size_t segments = 0;        // before near-duplicates were merged
  double seconds = 0;
};

// Throws std::runtime_error when the frames' depth holds no support plane.
RunDiscovery discover_candidates(const discovery::DiscoveryVideo& video);

}  // namespace slamm
