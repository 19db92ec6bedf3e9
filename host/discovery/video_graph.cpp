#include "host/discovery/video_graph.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace slamm::discovery {

std::vector<NodePair> video_graph_pairs(const WorkingVideo& video, double spatial_radius, int temporal_radius) {
  if (spatial_radius < 1 || temporal_radius < 0)
    throw std::invalid_argument("graph radii: spatial must be >= 1 and temporal >= 0");
  // Half of the disc's offsets, so that each unordered spatial pair is made once.
  std::vector<std::pair<int, int>> offsets;
  const int r = static_cast<int>(std::floor(spatial_radius));
  for (int dy = 0; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if ((dy > 0 || dx > 0) && dx * dx + dy * dy <= spatial_radius * spatial_radius) offsets.emplace_back(dx, dy);
  const int tn = (2 * temporal_radius + 1) * (2 * temporal_radius + 1);
  std::vector<NodePair> pairs;
  pairs.reserve(static_cast<std::size_t>(video.nodes()) * (offsets.size() + static_cast<std::size_t>(tn)));
  for (int t = 0; t < video.frames; ++t) {
    for (int y = 0; y < video.height; ++y) {
      for (int x = 0; x < video.width; ++x) {
        const int a = video.node(x, y, t);
        for (const auto& [dx, dy] : offsets) {
          const int xn = x + dx, yn = y + dy;
          if (xn < 0 || xn >= video.width || yn >= video.height) continue;
          pairs.push_back({a, video.node(xn, yn, t), static_cast<float>(dx * dx + dy * dy)});
        }
        if (t == 0) continue;
        const cv::Vec2f f = video.flow[static_cast<std::size_t>(t)](y, x);
        const float px = static_cast<float>(x) + f[0], py = static_cast<float>(y) + f[1];
        if (!std::isfinite(px) || !std::isfinite(py)) continue;
        const int cx = static_cast<int>(std::lround(px)), cy = static_cast<int>(std::lround(py));
        for (int oy = -temporal_radius; oy <= temporal_radius; ++oy)
          for (int ox = -temporal_radius; ox <= temporal_radius; ++ox) {
            const int xn = cx + ox, yn = cy + oy;
            if (xn < 0 || xn >= video.width || yn < 0 || yn >= video.height) continue;
            const float ex = static_cast<float>(xn) - px, ey = static_cast<float>(yn) - py;
            pairs.push_back({a, video.node(xn, yn, t - 1), ex * ex + ey * ey});
          }
      }
    }
  }
  return pairs;
}

}  // namespace slamm::discovery
