#include "robot/hardware/safety.h"

#include <fmt/format.h>

#include <cmath>

namespace slamm::hardware {
namespace {

using robot::ArmModel;

std::string waypoint_name(Side s, std::size_t k) {
  return fmt::format("{} arm waypoint {}", robot::to_string(s), k);
}

CommandResult check_structure(Side s, const std::vector<ArmWaypoint>& w) {
  double previous = 0;
  for (std::size_t k = 0; k < w.size(); ++k) {
    if (!std::isfinite(w[k].time) || !w[k].q.allFinite()) {
      return CommandResult::failure(CommandError::not_finite,
                                    waypoint_name(s, k) + ": non-finite time or position");
    }
    if (w[k].time < 0 || (k > 0 && w[k].time <= previous)) {
      return CommandResult::failure(
          CommandError::bad_timing,
          fmt::format("{}: time {} s after {} s (times must be >= 0 and increase)",
                      waypoint_name(s, k), w[k].time, previous));
    }
    previous = w[k].time;
  }
  return CommandResult::success();
}

CommandResult check_start(Side s, const std::vector<ArmWaypoint>& w, const JointVector& current,
                          double tolerance) {
  if (w.front().time > 0) return CommandResult::success();
  const JointVector gap = (w.front().q - current).cwiseAbs();
  Eigen::Index j = 0;
  if (gap.maxCoeff(&j) > tolerance) {
    return CommandResult::failure(
        CommandError::start_mismatch,
        fmt::format("{}: joint {} is at {:.4f} rad, the waypoint at t = 0 says {:.4f} (more "
                    "than {} rad apart)",
                    waypoint_name(s, 0), j, current[j], w.front().q[j], tolerance));
  }
  return CommandResult::success();
}

CommandResult check_joint_limits(Side s, const ArmModel& arm, const std::vector<ArmWaypoint>& w) {
  for (std::size_t k = 0; k < w.size(); ++k) {
    for (Eigen::Index j = 0; j < robot::kArmDof; ++j) {
      if (w[k].q[j] < arm.lower[j] || w[k].q[j] > arm.upper[j]) {
        return CommandResult::failure(
            CommandError::position_limit,
            fmt::format("{}: {} at {:.4f} rad, outside [{}, {}]", waypoint_name(s, k),
                        arm.joint_names[static_cast<std::size_t>(j)], w[k].q[j], arm.lower[j],
                        arm.upper[j]));
      }
    }
  }
  return CommandResult::success();
}

// The peak velocity of the interpolated motion (joint_trajectory.h), segment by segment.
CommandResult check_velocities(Side s, const ArmModel& arm, const ArmSpline& spline,
                               std::size_t first_waypoint, double scale) {
  for (std::size_t i = 0; i < spline.segment_count(); ++i) {
    const JointVector peak = spline.peak_velocity(i);
    for (Eigen::Index j = 0; j < robot::kArmDof; ++j) {
      const double limit = scale * arm.max_velocity[j];
      if (peak[j] > limit) {
        return CommandResult::failure(
            CommandError::velocity_limit,
            fmt::format("{}: {} reaches {:.3f} rad/s on the way there, limit {:.3f}",
                        waypoint_name(s, i + first_waypoint),
                        arm.joint_names[static_cast<std::size_t>(j)], peak[j], limit));
      }
    }
  }
  return CommandResult::success();
}

CommandResult check_endpoint(Side s, std::size_t k, const Eigen::Vector3d& p, const Workspace& ws) {
  const double floor = ws.table_top_z + ws.min_height_above_table;
  if (p.z() < floor) {
    return CommandResult::failure(
        CommandError::below_table,
        fmt::format("{}: end effector at z = {:.4f} m on the way there, below the table top "
                    "{:.4f} + {:.4f}",
                    waypoint_name(s, k), p.z(), ws.table_top_z, ws.min_height_above_table));
  }
  if (!ws.box.contains(p)) {
    return CommandResult::failure(
        CommandError::outside_workspace,
        fmt::format("{}: end effector at ({:.3f}, {:.3f}, {:.3f}) m on the way there, outside "
                    "the box ({:.3f}, {:.3f}, {:.3f}) - ({:.3f}, {:.3f}, {:.3f})",
                    waypoint_name(s, k), p.x(), p.y(), p.z(), ws.box.min().x(), ws.box.min().y(),
                    ws.box.min().z(), ws.box.max().x(), ws.box.max().y(), ws.box.max().z()));
  }
  return CommandResult::success();
}

// The endpoint along the interpolated motion, sampled finely enough that no joint moves more
// than `check_step` between samples, the waypoints themselves included. The start is not
// checked: an arm already outside may always be commanded back (its first sample is checked).
CommandResult check_path(Side s, const ArmModel& arm, const ArmSpline& spline,
                         std::size_t first_waypoint, const SafetyLimits& limits) {
  for (std::size_t i = 0; i < spline.segment_count(); ++i) {
    const double t0 = spline.segment_start(i), t1 = spline.segment_end(i);
    const double travel = spline.peak_velocity(i).maxCoeff() * (t1 - t0);
    const int n = std::max(1, static_cast<int>(std::ceil(travel / limits.check_step)));
    for (int k = 1; k <= n; ++k) {
      const JointVector q = spline.at(t0 + (t1 - t0) * (static_cast<double>(k) / n)).q;
      const CommandResult r = check_endpoint(
          s, i + first_waypoint, robot::endpoint_pose(arm, q).translation(), limits.workspace);
      if (!r.ok()) return r;
    }
  }
  return CommandResult::success();
}

}  // namespace

CommandResult check_trajectory(const robot::RobotModel& model, const SafetyLimits& limits,
                               const robot::RobotState& current,
                               const JointTrajectory& trajectory) {
  if (trajectory.empty()) {
    return CommandResult::failure(CommandError::empty_trajectory, "no waypoint for either arm");
  }
  for (Side s : robot::kSides) {
    const auto& w = trajectory.arm(s);
    if (w.empty()) continue;
    const ArmModel& arm = model.arm(s);
    const JointVector& q = s == Side::left ? current.left : current.right;
    for (const CommandResult& r :
         {check_structure(s, w), check_start(s, w, q, limits.start_tolerance),
          check_joint_limits(s, arm, w)}) {
      if (!r.ok()) return r;
    }
    // Only a well-formed trajectory can be interpolated. Segment i ends at waypoint i, or at
    // waypoint i - 1 when the first waypoint is at t = 0 (it is the start).
    const ArmSpline spline(w, q);
    const std::size_t first = w.front().time > 0 ? 0 : 1;
    if (CommandResult r = check_velocities(s, arm, spline, first, limits.velocity_scale); !r.ok())
      return r;
    // Last: forward kinematics along the path is the expensive check.
    if (CommandResult r = check_path(s, arm, spline, first, limits); !r.ok()) return r;
  }
  return CommandResult::success();
}

CommandResult check_head_pan(const robot::RobotModel& model, double target) {
  const robot::JointLimits& l = model.head().limits;
  if (!std::isfinite(target)) {
    return CommandResult::failure(CommandError::not_finite, "head pan target is not finite");
  }
  if (target < l.lower || target > l.upper) {
    return CommandResult::failure(
        CommandError::position_limit,
        fmt::format("head pan target {:.4f} rad outside [{}, {}]", target, l.lower, l.upper));
  }
  return CommandResult::success();
}

}  // namespace slamm::hardware
