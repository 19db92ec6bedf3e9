#include "robot/hardware/sim_motions.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace slamm::hardware {
namespace {

using robot::RobotState;

JointVector& arm_of(RobotState& s, Side side) { return side == Side::left ? s.left : s.right; }
const JointVector& arm_of(const RobotState& s, Side side) {
  return side == Side::left ? s.left : s.right;
}

// Counts consecutive steps on which a condition held.
class Settle {
 public:
  bool update(bool still, int needed) {
    count_ = still ? count_ + 1 : 0;
    return count_ >= needed;
  }

 private:
  int count_ = 0;
};

class TrajectoryMotion final : public SimMotion {
 public:
  TrajectoryMotion(const JointTrajectory& trajectory, const JointState& start,
                   const SimMotionSettings& settings)
      : end_(trajectory.duration()), settings_(settings) {
    for (Side s : robot::kSides) {
      if (!trajectory.arm(s).empty())
        splines_[static_cast<std::size_t>(s)].emplace(trajectory.arm(s), arm_of(start.position, s));
    }
  }

  CommandKind kind() const override { return CommandKind::trajectory; }

  std::optional<CommandResult> update(double elapsed, const JointState& measured,
                                      sim::RobotTargets& targets) override {
    double worst_lag = 0, worst_goal = 0, fastest = 0;
    std::string lagging;
    for (Side s : robot::kSides) {
      const auto& spline = splines_[static_cast<std::size_t>(s)];
      if (!spline) continue;
      const ArmSample now = spline->at(elapsed);
      arm_of(targets.position, s) = now.q;
      arm_of(targets.velocity, s) = now.velocity;
      arm_of(targets.acceleration, s) = now.acceleration;
      const JointVector& q = arm_of(measured.position, s);
      Eigen::Index j = 0;
      const double lag = (q - now.q).cwiseAbs().maxCoeff(&j);
      if (lag > worst_lag) {
        worst_lag = lag;
        lagging = fmt::format("{} arm joint {}", robot::to_string(s), j);
      }
      worst_goal = std::max(worst_goal, (q - spline->at(end_).q).cwiseAbs().maxCoeff());
      fastest = std::max(fastest, arm_of(measured.velocity, s).cwiseAbs().maxCoeff());
    }
    if (worst_lag > settings_.path_tolerance) {
      hold_here(measured, targets);
      return CommandResult::failure(
          CommandError::tracking_error,
          fmt::format("{} {:.3f} rad behind the trajectory at t = {:.3f} s (tolerance {})", lagging,
                      worst_lag, elapsed, settings_.path_tolerance));
    }
    if (elapsed < end_) return std::nullopt;
    if (settled_.update(
            worst_goal <= settings_.goal_tolerance && fastest <= settings_.settle_velocity,
            settings_.settle_steps)) {
      return CommandResult::success();
    }
    if (elapsed > end_ + settings_.goal_time) {
      return CommandResult::failure(
          CommandError::goal_not_reached,
          fmt::format("{:.4f} rad from the goal {} s after the last waypoint (tolerance {})",
                      worst_goal, settings_.goal_time, settings_.goal_tolerance));
    }
    return std::nullopt;
  }

 private:
  double end_;                                       // the last waypoint's time
  std::array<std::optional<ArmSpline>, 2> splines_;  // per Side; none: the arm holds
  SimMotionSettings settings_;
  Settle settled_;
};

// A target that moves from `from` to `to` at `speed` and then stays.
struct Ramp {
  double from = 0, to = 0, speed = 1;
  double duration() const { return std::abs(to - from) / speed; }
  double at(double t) const {
    if (t >= duration()) return to;
    return from + std::copysign(speed * std::max(t, 0.0), to - from);
  }
  double velocity(double t) const {
    return t >= duration() ? 0.0 : std::copysign(speed, to - from);
  }
};

class GripperMotion final : public SimMotion {
 public:
  GripperMotion(Side side, double from, double to, const SimMotionSettings& settings)
      : side_(side), ramp_{from, to, settings.gripper_speed}, settings_(settings) {}

  CommandKind kind() const override { return CommandKind::gripper; }

  std::optional<CommandResult> update(double elapsed, const JointState& measured,
                                      sim::RobotTargets& targets) override {
    const auto k = static_cast<std::size_t>(side_);
    targets.position.gripper[k] = ramp_.at(elapsed);
    // Done when the fingers stop: at the target, or against whatever they are squeezing.
    const bool still = std::abs(measured.velocity.gripper[k]) <= settings_.gripper_settle_velocity;
    if (settled_.update(elapsed >= ramp_.duration() && still, settings_.settle_steps)) {
      return CommandResult::success();
    }
    if (elapsed > ramp_.duration() + settings_.gripper_timeout) {
      return CommandResult::failure(
          CommandError::goal_not_reached,
          fmt::format("{} gripper still moving ({:.4f} m/s) {} s after its target arrived",
                      robot::to_string(side_), measured.velocity.gripper[k],
                      settings_.gripper_timeout));
    }
    return std::nullopt;
  }

 private:
  Side side_;
  Ramp ramp_;
  SimMotionSettings settings_;
  Settle settled_;
};

class HeadMotion final : public SimMotion {
 public:
  HeadMotion(double from, double to, const SimMotionSettings& settings)
      : ramp_{from, to, settings.head_speed}, settings_(settings) {}

  CommandKind kind() const override { return CommandKind::head_pan; }

  std::optional<CommandResult> update(double elapsed, const JointState& measured,
                                      sim::RobotTargets& targets) override {
    targets.position.head_pan = ramp_.at(elapsed);
    targets.velocity.head_pan = ramp_.velocity(elapsed);
    const bool there =
        std::abs(measured.position.head_pan - ramp_.to) <= settings_.head_tolerance &&
        std::abs(measured.velocity.head_pan) <= settings_.settle_velocity;
    if (settled_.update(elapsed >= ramp_.duration() && there, settings_.settle_steps)) {
      return CommandResult::success();
    }
    if (elapsed > ramp_.duration() + settings_.head_timeout) {
      return CommandResult::failure(
          CommandError::goal_not_reached,
          fmt::format("head pan at {:.4f} rad, target {:.4f}, {} s after the target arrived",
                      measured.position.head_pan, ramp_.to, settings_.head_timeout));
    }
    return std::nullopt;
  }

 private:
  Ramp ramp_;
  SimMotionSettings settings_;
  Settle settled_;
};

}  // namespace

void hold_here(const JointState& measured, sim::RobotTargets& targets) {
  targets.position.left = measured.position.left;
  targets.position.right = measured.position.right;
  targets.position.head_pan = measured.position.head_pan;
  targets.velocity = RobotState{};
  targets.acceleration = RobotState{};
}

std::unique_ptr<SimMotion> make_trajectory_motion(const JointTrajectory& trajectory,
                                                  const JointState& start,
                                                  const SimMotionSettings& settings) {
  return std::make_unique<TrajectoryMotion>(trajectory, start, settings);
}

std::unique_ptr<SimMotion> make_gripper_motion(Side side, double from, double to,
                                               const SimMotionSettings& settings) {
  return std::make_unique<GripperMotion>(side, from, to, settings);
}

std::unique_ptr<SimMotion> make_head_motion(double from, double to,
                                            const SimMotionSettings& settings) {
  return std::make_unique<HeadMotion>(from, to, settings);
}

}  // namespace slamm::hardware
