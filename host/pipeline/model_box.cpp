#include "host/pipeline/model_box.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <vector>

#include "host/core/circle_fit.h"

namespace slamm {

namespace {

// A point of the mesh's middle band in the volume's frame, with its surface normal's
// horizontal part (not normalised; zero on faces that look up or down).
struct SectionPoint {
  Eigen::Vector2d p, n;
};

// Area-weighted vertex normals (the cross products of the faces around each vertex).
std::vector<Eigen::Vector3d> vertex_normals(const Mesh& mesh) {
  std::vector<Eigen::Vector3d> n(mesh.positions.size(), Eigen::Vector3d::Zero());
  const auto at = [&](std::uint32_t i) {
    const auto& v = mesh.positions[i];
    return Eigen::Vector3d(v.x, v.y, v.z);
  };
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
    const Eigen::Vector3d face = (at(b) - at(a)).cross(at(c) - at(a));
    n[a] += face, n[b] += face, n[c] += face;
  }
  return n;
}

// The median angle (degrees) between the normals that are mostly horizontal and the
// directions from the circle's centre; 90 when there are none.
double median_normal_deviation(const std::vector<SectionPoint>& points, const CircleFit& c) {
  std::vector<double> deviation;
  for (const SectionPoint& s : points) {
    const Eigen::Vector2d radial = s.p - c.centre;
    if (s.n.norm() < 0.5 || radial.norm() < 1e-9) continue;
    deviation.push_back(std::acos(std::min(1.0, std::abs(radial.normalized().dot(s.n.normalized())))));
  }
  if (deviation.empty()) return 90;
  const auto mid = deviation.begin() + static_cast<std::ptrdiff_t>(deviation.size() / 2);
  std::nth_element(deviation.begin(), mid, deviation.end());
  return *mid * 180 / std::numbers::pi;
}

// The circle of the section, when it is one (one pass of trimming: speckle and a figure's
// goggles are not its body).
std::optional<CircleFit> round_section(const std::vector<SectionPoint>& section, const Eigen::Vector3d& extents,
                                       const RoundnessRule& rule) {
  if (section.size() < rule.min_points) return std::nullopt;
  std::vector<Eigen::Vector2d> points;
  for (const SectionPoint& s : section) points.push_back(s.p);
  std::optional<CircleFit> c = fit_circle(points);
  if (!c) return std::nullopt;
  std::vector<SectionPoint> kept;
  const double keep = 3 * std::max(c->rms, 0.001);
  for (const SectionPoint& s : section) {
    if (std::abs((s.p - c->centre).norm() - c->radius) <= keep) kept.push_back(s);
  }
  if (kept.size() < rule.min_points || kept.size() < section.size() * 9 / 10) return std::nullopt;
  points.clear();
  for (const SectionPoint& s : kept) points.push_back(s.p);
  c = fit_circle(points);
  if (!c || c->rms > rule.max_rms_m || c->rms > rule.max_rms_share * c->radius || c->arc_deg < rule.min_arc_deg ||
      2 * c->radius > rule.max_width_over_seen * std::max(extents.x(), extents.y()) ||
      median_normal_deviation(kept, *c) > rule.max_normal_deg) {
    return std::nullopt;
  }
  return c;
}

}  // namespace

ModelBox model_box(const objects::ObjectModel& model, const Mesh& mesh, const RoundnessRule& rule) {
  if (mesh.empty()) throw std::invalid_argument("model_box: the model has no surface");
  const Pose& object_from_volume = model.volume().config().world_from_volume;
  const Pose volume_from_object = object_from_volume.inverse();
  std::vector<Eigen::Vector3d> vertices;  // in the volume's frame
  vertices.reserve(mesh.positions.size());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& v : mesh.positions) {
    const Eigen::Vector3d& p = vertices.emplace_back(volume_from_object * Eigen::Vector3d(v.x, v.y, v.z));
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  ModelBox box;
  box.extents = hi - lo;
  Eigen::Vector3d centre = (lo + hi) / 2;
  // The volume's third axis is the support plane's normal (the discovered box's): up, in the
  // model's frame. Fitted in slices: a model whose object stands a few degrees off the
  // volume's axis (E's estimate of its turn is a little off, and what it fused follows) has its
  // section's centre shift by millimetres over the band's height, which one circle for the
  // whole band takes for noise (the default scene's figure: 1.7 mm rms over the band, 1.0 in
  // the world's).
  const std::vector<Eigen::Vector3d> normals = vertex_normals(mesh);
  std::vector<std::vector<SectionPoint>> slices(static_cast<std::size_t>(rule.slices));
  const double z0 = lo.z() + rule.band_low * box.extents.z();
  const double slice = (rule.band_high - rule.band_low) * box.extents.z() / rule.slices;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector3d& p = vertices[i];
    const double k = std::floor((p.z() - z0) / slice);
    if (!(k >= 0 && k < rule.slices)) continue;
    const Eigen::Vector3d n = volume_from_object.linear() * normals[i].normalized();
    slices[static_cast<std::size_t>(k)].push_back({p.head<2>(), n.head<2>()});
  }
  Eigen::Vector2d axis = Eigen::Vector2d::Zero();
  double radius = 0;
  int round = 0;
  for (const auto& points : slices) {
    if (const auto c = round_section(points, box.extents, rule)) {
      axis += c->centre;
      radius = std::max(radius, c->radius);
      ++round;
    }
  }
  if (2 * round > rule.slices) {
    box.round = true;
    centre.head<2>() = axis / round;
    box.extents.head<2>().setConstant(2 * radius);
  }
  box.world_from_box = model.world_from_object() * object_from_volume * Eigen::Translation3d(centre);
  return box;
}

planning::ObjectEstimate model_estimate(const ModelBox& box, const std::string& name) {
  planning::ObjectEstimate e;
  e.name = name;
  e.T_world_object = box.world_from_box;
  e.extents = box.extents;
  if (box.round) e.kind = sim::ShapeKind::kCylinder;
  return e;
}

}  // namespace slamm
