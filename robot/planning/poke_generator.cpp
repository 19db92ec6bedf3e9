#include "robot/planning/poke_generator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "robot/planning/grasp_generator.h"

namespace slamm::planning {
namespace {

// Footprint radius: the farthest corner of the box from its centre, in the horizontal plane.
double footprint_radius(const Eigen::Matrix3d& R, const Eigen::Vector3d& extents) {
  double r = 0;
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) {
        const Eigen::Vector3d corner =
            R * Eigen::Vector3d(sx * extents.x(), sy * extents.y(), sz * extents.z()) / 2;
        r = std::max(r, corner.head<2>().norm());
      }
  return r;
}

double point_segment_distance_2d(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-18), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// True when every corner of the target's box, moved by `shift`, lies on the table top at
// least `margin` inside its edges.
bool stays_on_table(const TargetBox& t, const Eigen::Vector3d& shift, const TableTop& table,
                    double margin) {
  const Eigen::Isometry3d T_top_base = table.T_base_top.inverse();
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) {
        const Eigen::Vector3d corner =
            t.T_base_box *
            Eigen::Vector3d(sx * t.extents.x() / 2, sy * t.extents.y() / 2, sz * t.extents.z() / 2);
        const Eigen::Vector3d p = T_top_base * (corner + shift);
        if (std::abs(p.x()) > table.size.x() / 2 - margin ||
            std::abs(p.y()) > table.size.y() / 2 - margin)
          return false;
      }
  return true;
}

}  // namespace

std::vector<PokeCandidate> generate_pokes(const TargetBox& t, const PlanningScene& scene,
                                          const GripperGeometry& g, const PokeOptions& o) {
  const Eigen::Isometry3d T_base_world = scene.T_world_base.inverse();
  const double table_z = scene.table.T_base_top.translation().z();
  const Eigen::Vector3d c = t.centre();
  const double r_target = footprint_radius(t.T_base_box.linear(), t.extents);
  const double height = t.top_z() - table_z;
  const double z = table_z + std::max(o.height_fraction * height, o.table_clearance + g.tip_beyond);
  struct Other {
    Eigen::Vector2d centre;
    double radius;
  };
  std::vector<Other> others;
  for (const ObjectEstimate& e : scene.objects) {
    const Eigen::Isometry3d T = T_base_world * e.T_world_object;
    others.push_back({T.translation().head<2>(), footprint_radius(T.linear(), e.extents)});
  }
  Eigen::Vector3d away = c;  // from the robot's base (the base frame's origin) to the object
  away.z() = 0;
  away.normalize();
  struct Scored {
    PokeCandidate poke;
    double score;
  };
  std::vector<Scored> scored;
  for (int i = 0; i < o.directions; ++i) {
    const double angle = 2 * std::numbers::pi * i / o.directions;
    const Eigen::Vector3d d(std::cos(angle), std::sin(angle), 0);
    const double h = t.half_extent_along(d);
    PokeCandidate p;
    p.direction = d;
    // The finger's push face starts `standoff` before the near face and ends past_centre
    // beyond the centre: the object travels from first contact to the end of the push.
    p.push_distance = o.past_centre + g.finger_half_thickness + h;
    if (!stays_on_table(t, d * p.push_distance, scene.table, o.table_edge_margin)) continue;
    const Eigen::Vector2d from = c.head<2>(), to = (c + d * p.push_distance).head<2>();
    p.clearance = std::numeric_limits<double>::infinity();
    for (const Other& other : others)
      p.clearance = std::min(
          p.clearance, point_segment_distance_2d(other.centre, from, to) - other.radius - r_target);
    // Ties among clear directions go to pushing away from the robot, which the arm reaches
    // without wrapping around the object.
    const double score = std::min(p.clearance, o.enough_clearance) + 0.01 * d.dot(away);
    for (const double tilt : o.tilts_deg) {
      // Lean the approach (endpoint z, from the hand to the fingertips) away from the robot.
      const Eigen::Vector3d lean_axis = Eigen::Vector3d::UnitZ().cross(away).normalized();
      const Eigen::Vector3d a =
          Eigen::AngleAxisd(-tilt * std::numbers::pi / 180, lean_axis) * -Eigen::Vector3d::UnitZ();
      // A finger leaning against the push leads with the part above its tip, up to the
      // object's top: start that much earlier.
      const double above = std::max(0.0, t.top_z() - z) / std::max(-a.z(), 0.1);
      const double lead = std::max(0.0, -d.dot(a)) * above;
      Eigen::Vector3d start = c - d * (h + g.finger_half_thickness + o.standoff + lead);
      Eigen::Vector3d end = c + d * o.past_centre;
      start.z() = end.z() = z;
      p.tilt_deg = tilt;
      for (double sign : {1.0, -1.0}) {
        const Eigen::Matrix3d R = gripper_orientation(a, sign * Eigen::Vector3d::UnitZ().cross(d));
        p.start.linear() = p.end.linear() = R;
        p.start.translation() = start;
        p.end.translation() = end;
        scored.push_back({p, score});
      }
    }
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const Scored& a, const Scored& b) { return a.score > b.score; });
  std::vector<PokeCandidate> out;
  for (const Scored& s : scored) out.push_back(s.poke);
  return out;
}

}  // namespace slamm::planning
