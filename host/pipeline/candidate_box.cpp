#include "host/pipeline/candidate_box.h"

#include <algorithm>

namespace slamm {

OrientedBox candidate_box(const discovery::Candidate& c, const discovery::SupportPlane& plane) {
  OrientedBox box;
  box.axes = c.axes_world;
  // Right-handed, with the third axis the plane's normal (major x minor = normal).
  box.axes.col(2) = plane.normal;
  box.axes.col(1) = plane.normal.cross(box.axes.col(0)).normalized();
  box.axes.col(0) = box.axes.col(1).cross(plane.normal).normalized();
  const double height = std::max(c.height_m, 0.005);  // a flat item (the sheet) is still a slab
  const Eigen::Vector3d on_plane = c.centroid_world - plane.height(c.centroid_world) * plane.normal;
  box.centre = on_plane + 0.5 * height * plane.normal;
  box.extents = {c.extents_m.x(), c.extents_m.y(), height};
  return box;
}

planning::ObjectEstimate candidate_estimate(const discovery::Candidate& c, const discovery::SupportPlane& plane,
                                            const std::string& name) {
  const OrientedBox box = candidate_box(c, plane);
  planning::ObjectEstimate e;
  e.name = name;
  e.T_world_object.linear() = box.axes;
  e.T_world_object.translation() = box.centre;
  e.extents = box.extents;
  return e;
}

std::vector<std::size_t> distinct_candidates(const std::vector<OrientedBox>& boxes,
                                             const std::vector<std::size_t>& pixel_counts) {
  std::vector<std::size_t> order(boxes.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pixel_counts[a] > pixel_counts[b]; });
  std::vector<std::size_t> kept;
  for (const std::size_t i : order) {
    bool duplicate = false;
    for (const std::size_t j : kept) {
      const double smaller = std::min(std::min(boxes[i].extents.x(), boxes[i].extents.y()),
                                      std::min(boxes[j].extents.x(), boxes[j].extents.y()));
      duplicate = duplicate || (boxes[i].centre - boxes[j].centre).norm() < 0.5 * smaller;
    }
    if (!duplicate) kept.push_back(i);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

}  // namespace slamm
