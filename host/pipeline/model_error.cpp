#include "host/pipeline/model_error.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_map>
#include <vector>

#include "robot/sim/shape_sdf.h"

namespace slamm {

std::optional<SurfaceError> surface_error(const Mesh& mesh, const Pose& sim_from_mesh, const sim::SceneObject& object,
                                          const Pose& T_world_object) {
  if (mesh.positions.empty()) return std::nullopt;
  std::vector<double> d;
  d.reserve(mesh.positions.size());
  for (const auto& v : mesh.positions) {
    const Eigen::Vector3d p = sim_from_mesh * Eigen::Vector3d(v.x, v.y, v.z);
    d.push_back(std::abs(sim::signed_distance(object, T_world_object, p)));
  }
  SurfaceError e;
  e.vertices = d.size();
  double sum = 0;
  for (const double x : d) sum += x;
  e.mean_mm = 1000 * sum / static_cast<double>(d.size());
  const auto k = static_cast<std::ptrdiff_t>(0.9 * static_cast<double>(d.size() - 1));
  std::nth_element(d.begin(), d.begin() + k, d.end());
  e.p90_mm = 1000 * d[static_cast<std::size_t>(k)];
  return e;
}

namespace {

// Half the size of a part's bounding box in its own frame.
Eigen::Vector3d half_size(const sim::Shape& s) {
  switch (s.kind) {
    case sim::ShapeKind::kBox: return s.extents / 2;
    case sim::ShapeKind::kSphere: return Eigen::Vector3d::Constant(s.radius);
    case sim::ShapeKind::kCylinder:
    case sim::ShapeKind::kCapsule: return {s.radius, s.radius, s.length / 2};
  }
  return Eigen::Vector3d::Zero();
}

// Mesh vertices bucketed in cells of `cell`, so that the vertices near a point are those of
// the 27 cells around it.
class VertexCells {
 public:
  VertexCells(const Mesh& mesh, const Pose& sim_from_mesh, double cell) : cell_(cell) {
    for (const auto& v : mesh.positions) {
      const Eigen::Vector3d p = sim_from_mesh * Eigen::Vector3d(v.x, v.y, v.z);
      cells_[key(index(p))].push_back(p);
    }
  }
  bool any_within(const Eigen::Vector3d& p, double r) const {
    const Eigen::Vector3i c = index(p);
    for (int dz = -1; dz <= 1; ++dz) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (const auto& q : it->second) {
            if ((q - p).squaredNorm() <= r * r) return true;
          }
        }
      }
    }
    return false;
  }

 private:
  Eigen::Vector3i index(const Eigen::Vector3d& p) const { return (p / cell_).array().floor().cast<int>(); }
  static std::int64_t key(const Eigen::Vector3i& c) {
    return (std::int64_t{c.x()} & 0x1fffff) | (std::int64_t{c.y()} & 0x1fffff) << 21 | (std::int64_t{c.z()} & 0x1fffff) << 42;
  }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<Eigen::Vector3d>> cells_;
};

}  // namespace

SurfaceCoverage surface_coverage(const Mesh& mesh, const Pose& sim_from_mesh, const sim::SceneObject& object,
                                 const Pose& T_world_object, double radius, double spacing) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& part : object.parts) {
    const Pose T = T_world_object * part.T_object_part;
    const Eigen::Vector3d h = half_size(part.shape);
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d corner = T * Eigen::Vector3d((c & 1 ? 1 : -1) * h.x(), (c & 2 ? 1 : -1) * h.y(),
                                                         (c & 4 ? 1 : -1) * h.z());
      lo = lo.cwiseMin(corner), hi = hi.cwiseMax(corner);
    }
  }
  lo.array() -= 2 * spacing, hi.array() += 2 * spacing;
  const VertexCells vertices(mesh, sim_from_mesh, radius);
  const auto sdf = [&](const Eigen::Vector3d& p) { return sim::signed_distance(object, T_world_object, p); };
  // Samples and covered samples: the four sides, the top, the bottom.
  constexpr std::size_t kTop = 4, kBottom = 5;
  std::array<double, 6> n{}, covered{};
  const Eigen::Vector3i steps = ((hi - lo) / spacing).array().ceil().cast<int>();
  for (int k = 0; k <= steps.z(); ++k) {
    for (int j = 0; j <= steps.y(); ++j) {
      for (int i = 0; i <= steps.x(); ++i) {
        const Eigen::Vector3d p = lo + spacing * Eigen::Vector3d(i, j, k);
        if (std::abs(sdf(p)) > spacing / 2) continue;  // a shell one sample thick
        const double h = spacing / 4;
        const Eigen::Vector3d g(sdf(p + Eigen::Vector3d(h, 0, 0)) - sdf(p - Eigen::Vector3d(h, 0, 0)),
                                sdf(p + Eigen::Vector3d(0, h, 0)) - sdf(p - Eigen::Vector3d(0, h, 0)),
                                sdf(p + Eigen::Vector3d(0, 0, h)) - sdf(p - Eigen::Vector3d(0, 0, h)));
        if (g.norm() == 0) continue;
        const Eigen::Vector3d normal = g.normalized();
        const double sin45 = std::sqrt(0.5);
        std::size_t side = normal.z() < -sin45 ? kBottom : kTop;
        if (std::abs(normal.z()) <= sin45) {
          const double azimuth = std::atan2(normal.y(), normal.x());  // -pi..pi, east at 0
          side = static_cast<std::size_t>(std::lround(azimuth / (std::numbers::pi / 2)) + 4) % 4;
        }
        n[side] += 1;
        covered[side] += vertices.any_within(p, radius);
      }
    }
  }
  SurfaceCoverage c;
  double all = 0, all_covered = 0;
  const auto share = [&](std::size_t s) { return n[s] > 0 ? covered[s] / n[s] : 1; };  // nothing there to cover
  for (std::size_t s = 0; s < kBottom; ++s) all += n[s], all_covered += covered[s];
  for (std::size_t s = 0; s < 4; ++s) c.sides[s] = share(s);
  c.top = share(kTop);
  c.bottom = share(kBottom);
  c.all = all > 0 ? all_covered / all : 0;
  return c;
}

}  // namespace slamm
