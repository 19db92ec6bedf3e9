#include "robot/planning/grasp_generator.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace slamm::planning {
namespace {

// Horizontal closing (or approach) directions: the box's two horizontal axes, or evenly spread
// ones for a round object. Both signs: the wrist reaches them differently.
std::vector<Eigen::Vector3d> horizontal_directions(const TargetBox& t, int round_directions) {
  std::vector<Eigen::Vector3d> out;
  if (t.round()) {
    for (int i = 0; i < round_directions; ++i) {
      const double a = 2 * std::numbers::pi * i / round_directions;
      out.emplace_back(std::cos(a), std::sin(a), 0);
    }
    return out;
  }
  for (const Eigen::Vector3d& a : t.horizontal_axes()) {
    out.push_back(a);
    out.push_back(-a);
  }
  return out;
}

bool fits(double width, const GripperGeometry& g, const GraspOptions& o) {
  return width >= g.closed_width && width + 2 * o.finger_clearance <= g.open_width;
}

GraspCandidate make(GraspCandidate::Kind kind, const Eigen::Vector3d& endpoint,
                    const Eigen::Vector3d& approach, const Eigen::Vector3d& closing, double width,
                    const GraspOptions& o) {
  GraspCandidate c;
  c.kind = kind;
  c.width = width;
  c.grasp.linear() = gripper_orientation(approach, closing);
  c.grasp.translation() = endpoint;
  c.pre_grasp = c.grasp;
  c.pre_grasp.translation() -= approach * o.pre_grasp_distance;
  return c;
}

}  // namespace

const char* to_string(GraspCandidate::Kind kind) {
  return kind == GraspCandidate::Kind::top_down ? "top-down" : "side";
}

Eigen::Matrix3d gripper_orientation(const Eigen::Vector3d& approach,
                                    const Eigen::Vector3d& closing) {
  Eigen::Matrix3d r;
  r.col(2) = approach.normalized();
  r.col(1) = (closing - closing.dot(r.col(2)) * r.col(2)).normalized();
  r.col(0) = r.col(1).cross(r.col(2));
  return r;
}

std::vector<GraspCandidate> generate_grasps(const TargetBox& t, const GripperGeometry& g,
                                            double table_z, const Eigen::Vector3d& shoulder,
                                            const GraspOptions& o) {
  std::vector<GraspCandidate> top, side;
  const Eigen::Vector3d c = t.centre();
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d reach = c - shoulder;
  reach.z() = 0;
  reach.normalize();
  const auto directions = horizontal_directions(t, o.round_directions);
  // Top-down: the endpoint goes as deep as the palm (behind the object's top) and the table
  // (under the fingertips) allow; the fingers must still reach over enough of the object.
  {
    const Eigen::Vector3d a = -up;
    const double h = t.half_extent_along(a);
    const double depth = std::min(-h + g.palm_depth - o.palm_clearance,
                                  (c.z() - table_z) - o.table_clearance - g.tip_beyond);
    if (depth + g.tip_beyond + h >= o.min_overlap) {
      for (const Eigen::Vector3d& closing : directions) {
        const double width = 2 * t.half_extent_along(closing);
        if (!fits(width, g, o)) continue;
        GraspCandidate k =
            make(GraspCandidate::Kind::top_down, c + a * depth, a, closing, width, o);
        k.label = "top-down, fingers closing across " +
                  std::to_string(static_cast<int>(std::lround(1000 * width))) + " mm";
        top.push_back(std::move(k));
      }
    }
  }
  // Side: horizontal approach, fingers closing horizontally, as low as the gripper body's
  // clearance over the table allows but not above the object's top less the finger overlap.
  for (const Eigen::Vector3d& a : directions) {
    const Eigen::Vector3d closing = up.cross(a);
    const double width = 2 * t.half_extent_along(closing);
    if (!fits(width, g, o)) continue;
    const double z = std::max(c.z(), table_z + g.body_half_height + o.side_table_clearance);
    if (z > t.top_z() - g.finger_half_thickness - o.min_overlap / 2) continue;
    const double h = t.half_extent_along(a);
    const double depth = std::min(-h + g.palm_depth - o.palm_clearance, h);
    if (depth + g.tip_beyond + h < o.min_overlap) continue;
    Eigen::Vector3d at = c + a * depth;
    at.z() = z;
    GraspCandidate k = make(GraspCandidate::Kind::side, at, a, closing, width, o);
    k.label = "side, fingers closing across " +
              std::to_string(static_cast<int>(std::lround(1000 * width))) + " mm";
    side.push_back(std::move(k));
  }
  // Top-down: fingers closing across the reach direction suit the wrist's natural yaw; side:
  // approaching along the reach direction (from the robot's side of the object).
  std::stable_sort(top.begin(), top.end(), [&](const GraspCandidate& x, const GraspCandidate& y) {
    return std::abs(x.grasp.linear().col(1).dot(reach)) <
           std::abs(y.grasp.linear().col(1).dot(reach));
  });
  std::stable_sort(side.begin(), side.end(), [&](const GraspCandidate& x, const GraspCandidate& y) {
    return x.grasp.linear().col(2).dot(reach) > y.grasp.linear().col(2).dot(reach);
  });
  top.insert(top.end(), side.begin(), side.end());
  return top;
}

}  // namespace slamm::planning
