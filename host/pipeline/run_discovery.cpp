#include "host/pipeline/run_discovery.h"

#include <chrono>
#include <stdexcept>

#include "host/discovery/spectral_superpixels.h"

namespace slamm {

RunDiscovery discover_candidates(const discovery::DiscoveryVideo& video) {
  const auto start = std::chrono::steady_clock::now();
  RunDiscovery d;
  const auto plane = discovery::fit_support_plane(video);
  if (!plane) throw std::runtime_error("discover: no support plane in the exploration frames' depth");
  d.plane = *plane;
  discovery::SpectralTimings timings;
  d.labels = discovery::spectral_segments(video, {}, {}, &timings);
  const std::vector<discovery::Candidate> segments = discovery::extract_candidates(video, d.labels, d.plane);
  d.segments = segments.size();
  std::vector<OrientedBox> segment_boxes;
  std::vector<std::size_t> pixel_counts;
  for (const auto& c : segments) {
    segment_boxes.push_back(candidate_box(c, d.plane));
    pixel_counts.push_back(c.pixel_count);
  }
  for (const std::size_t i : distinct_candidates(segment_boxes, pixel_counts)) {
    d.candidates.push_back(segments[i]);
    d.boxes.push_back(segment_boxes[i]);
  }
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return d;
}

}  // namespace slamm
