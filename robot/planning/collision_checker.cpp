#include "robot/planning/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "robot/kinematics/sampling.h"
#include "robot/planning/distance.h"

namespace slamm::planning {
namespace {

// A bound on the distance of any point of c from the origin of the frame its pose is in.
double reach_from_origin(const Convex& c) {
  return c.pose.translation().norm() + c.half.norm() + c.radius;
}

}  // namespace

CollisionChecker::CollisionChecker(const RobotCollisionModel& robot, const PlanningScene& scene,
                                   const Obstacle* target, robot::Side arm,
                                   const robot::RobotState& state, StageRules rules)
    : robot_(robot), arm_(arm), rules_(std::move(rules)), workspace_(scene.workspace) {
  if (workspace_.bounded()) {
    const Eigen::Vector3d in = Eigen::Vector3d::Constant(rules_.workspace_margin);
    workspace_.box = Eigen::AlignedBox3d(workspace_.box.min() + in, workspace_.box.max() - in);
  }
  robot::RobotState s = state;
  s.gripper[static_cast<std::size_t>(arm)] = rules_.gripper;
  const auto poses = robot::link_poses(robot.model(), s);
  const robot::ArmModel& am = arm_model();
  const auto& links = robot.links();
  std::vector<std::size_t> anchor_link(robot::kArmDof);
  for (std::size_t k = 0; k < robot::kArmDof; ++k)
    anchor_link[k] = *robot.model().link_index(am.link_names[k]);
  for (std::size_t g = 0; g < links.size(); ++g) {
    const LinkGeometry& lg = links[g];
    if (lg.arm == arm) {
      const auto k = static_cast<std::size_t>(lg.anchor);
      const Eigen::Isometry3d T = poses[anchor_link[k]].inverse() * poses[lg.link];
      for (const Convex& c : lg.shapes)
        moving_.push_back({transformed(T, c), lg.anchor, static_cast<int>(g),
                           lg.finger ? Role::finger : Role::link, lg.name});
    } else {
      for (const Convex& c : lg.shapes) {
        const Convex placed = transformed(poses[lg.link], c);
        fixed_robot_.push_back({placed, bounds(placed), lg.name, static_cast<int>(g)});
      }
    }
  }
  for (const Convex& c : rules_.carried)
    moving_.push_back({c, robot::kArmDof - 1, -1, Role::carried, "carried object"});
  const auto add_obstacle = [&](const Obstacle& o, bool is_target) {
    for (const Convex& c : o.parts)
      environment_.push_back(
          {c, bounds(c), o.name, -1, is_target, o.kind == Obstacle::Kind::table});
  };
  for (const Obstacle& o : scene.obstacles) add_obstacle(o, false);
  if (target) add_obstacle(*target, true);
  for (const Placed& f : fixed_robot_) {
    std::vector<int> pairs;
    for (std::size_t i = 0; i < moving_.size(); ++i) {
      const int g = moving_[i].geometry;
      if (g < 0 ||
          robot.pair_checked(static_cast<std::size_t>(g), static_cast<std::size_t>(f.geometry)))
        pairs.push_back(static_cast<int>(i));
    }
    fixed_pairs_.push_back(std::move(pairs));
  }
  for (std::size_t i = 0; i < moving_.size(); ++i) {
    for (std::size_t j = i + 1; j < moving_.size(); ++j) {
      const Moving &a = moving_[i], &b = moving_[j];
      if (a.anchor == b.anchor) continue;  // rigid relative to each other: nothing changes
      const bool carried = a.role == Role::carried || b.role == Role::carried;
      if (!carried && !robot.pair_checked(static_cast<std::size_t>(a.geometry),
                                          static_cast<std::size_t>(b.geometry)))
        continue;
      self_pairs_.push_back({static_cast<int>(i), static_cast<int>(j)});
    }
  }
  // Lever arms: a point carried by anchor link k is at most sum_{i=j+1..k} |origin_i| + its
  // distance from link k's origin away from joint j's axis (rotations keep lengths).
  lever_.setZero();
  for (const Moving& m : moving_) {
    double r = reach_from_origin(m.local);
    for (int j = m.anchor; j >= 0; --j) {
      lever_[j] = std::max(lever_[j], r);
      r += am.origins[static_cast<std::size_t>(j)].translation().norm();
    }
  }
}

const robot::ArmModel& CollisionChecker::arm_model() const { return robot_.model().arm(arm_); }

bool CollisionChecker::environment_skipped(const Moving& m, const Placed& e) const {
  return (e.target && m.role == Role::finger && rules_.fingers_may_touch_target) ||
         (e.table && m.role == Role::carried && rules_.carried_may_touch_table);
}

bool CollisionChecker::scan(const JointVector& q, Contact* first, Contact* worst) const {
  const robot::ArmFrames frames = robot::arm_frames(arm_model(), q);
  posed_.clear();
  boxes_.clear();
  for (const Moving& m : moving_) {
    posed_.push_back(transformed(frames.links[static_cast<std::size_t>(m.anchor)], m.local));
    boxes_.push_back(bounds(posed_.back()));
  }
  Aabb all = boxes_.front();
  for (const Aabb& b : boxes_) all = merged(all, b);
  const double outer = std::max(rules_.margin, rules_.self_margin);
  bool contact = false;
  // The workspace: one point, cheaper than any pair, so a plain validity check tests it first.
  // A first-contact report tests it last, so that an arm in the table is reported as touching
  // the table (the workspace floor is the table top) rather than as leaving the workspace. Not
  // part of a full report (that measures pairs; workspace_clearance() measures this).
  const auto outside_workspace = [&] {
    if (worst || !workspace_.bounded()) return false;
    const double gap = workspace_.clearance(frames.endpoint.translation());
    if (gap < 0 && first) *first = {"endpoint", "workspace", gap};
    return gap < 0;
  };
  if (!first && outside_workspace()) return true;
  // One pair: true when the scan may stop (a contact, and no full report asked for). Boxes
  // farther apart than the margin cannot be in contact; a full report measures every pair.
  const auto test = [&](std::size_t i, const Convex& b, const Aabb& bb, double margin,
                        const std::string& other) {
    if (!worst && separated(boxes_[i], bb, margin)) return false;
    const double gap = distance(posed_[i], b) - margin;
    if (worst && gap < worst->distance) *worst = {moving_[i].name, other, gap};
    if (gap >= 0) return false;
    if (!contact && first) *first = {moving_[i].name, other, gap};
    contact = true;
    return worst == nullptr;
  };
  for (const Placed& e : environment_) {
    if (!worst && separated(all, e.box, outer)) continue;
    for (std::size_t i = 0; i < moving_.size(); ++i) {
      if (environment_skipped(moving_[i], e)) continue;
      if (test(i, e.shape, e.box, rules_.margin, e.name)) return true;
    }
  }
  for (std::size_t f = 0; f < fixed_robot_.size(); ++f) {
    const Placed& p = fixed_robot_[f];
    if (!worst && separated(all, p.box, outer)) continue;
    for (const int i : fixed_pairs_[f]) {
      if (test(static_cast<std::size_t>(i), p.shape, p.box, rules_.self_margin, p.name))
        return true;
    }
  }
  for (const auto& [i, j] : self_pairs_) {
    const auto a = static_cast<std::size_t>(i), b = static_cast<std::size_t>(j);
    if (test(a, posed_[b], boxes_[b], rules_.self_margin, moving_[b].name)) return true;
  }
  if (!contact && first && outside_workspace()) return true;
  return contact;
}

bool CollisionChecker::valid(const JointVector& q) const {
  if (!robot::within_limits(arm_model(), q)) return false;
  return !scan(q, nullptr, nullptr);
}

std::optional<Contact> CollisionChecker::first_contact(const JointVector& q) const {
  const robot::ArmModel& am = arm_model();
  for (int j = 0; j < robot::kArmDof; ++j) {
    if (q[j] < am.lower[j] || q[j] > am.upper[j])
      return Contact{am.joint_names[static_cast<std::size_t>(j)], "joint limit", 0};
  }
  Contact c;
  if (scan(q, &c, nullptr)) return c;
  return std::nullopt;
}

Contact CollisionChecker::worst_pair(const JointVector& q) const {
  Contact worst{"", "", std::numeric_limits<double>::infinity()};
  scan(q, nullptr, &worst);
  return worst;
}

double CollisionChecker::workspace_clearance(const JointVector& q) const {
  return workspace_.clearance(robot::endpoint_pose(arm_model(), q).translation());
}

double CollisionChecker::point_travel_bound(const JointVector& a, const JointVector& b) const {
  return lever_.dot((b - a).cwiseAbs());
}

int CollisionChecker::motion_steps(const JointVector& a, const JointVector& b) const {
  const double by_point = point_travel_bound(a, b) / rules_.step_m;
  const double by_joint = (b - a).cwiseAbs().maxCoeff() / rules_.step_rad;
  return std::max(1, static_cast<int>(std::ceil(std::max(by_point, by_joint))));
}

bool CollisionChecker::motion_valid(const JointVector& a, const JointVector& b) const {
  const int n = motion_steps(a, b);
  for (int i = 1; i <= n; ++i) {
    if (!valid(a + (b - a) * (static_cast<double>(i) / n))) return false;
  }
  return true;
}

}  // namespace slamm::planning
