#include "robot/hardware/sim_robot.h"

#include <cmath>
#include <stdexcept>

#include "robot/hardware/scene_safety.h"

namespace slamm::hardware {

SimRobot::SimRobot(const sim::Scene& scene, const SimRobotOptions& options)
    : RobotInterface(robot::baxter_model(), options.safety.value_or(scene_safety_limits(scene))),
      world_(scene, model(), options.physics),
      settings_(options.motion) {
  world_.place_robot(options.initial.value_or(sim::neutral_robot_state(model())));
  targets_ = world_.robot_targets();
}

JointState SimRobot::read_joint_state() {
  return {world_.robot_positions(), world_.robot_velocities(), world_.time()};
}

void SimRobot::step(int steps) {
  if (!diverged_.empty()) throw std::runtime_error(diverged_);
  for (int i = 0; i < steps; ++i) {
    if (motion_) {
      // Targets at the start of the step: MuJoCo's semi-implicit Euler moves the joint by
      // h * v after the servo force is computed, so this lands on the trajectory at the end
      // of the step (aiming at the end instead led the trajectory by one step, v h).
      const double elapsed = world_.time() - started_at_;
      if (auto result = motion_->update(elapsed, read_joint_state(), targets_)) {
        finish(std::move(*result));
      }
    }
    world_.set_robot_targets(targets_);
    try {
      world_.step();
    } catch (const std::runtime_error& e) {
      // A diverged simulation cannot go on; whatever was running has failed.
      diverged_ = e.what();
      if (motion_) finish(CommandResult::failure(CommandError::backend_failure, diverged_));
      throw;
    }
  }
}

void SimRobot::advance(double seconds) {
  step(static_cast<int>(std::lround(seconds / world_.timestep())));
}

void SimRobot::begin(std::unique_ptr<SimMotion> motion) {
  status_ = {CommandStatus::State::running, motion->kind(), CommandResult::success()};
  motion_ = std::move(motion);
  started_at_ = world_.time();
}

void SimRobot::finish(CommandResult result) {
  status_.state = CommandStatus::State::finished;
  status_.result = std::move(result);
  motion_.reset();
}

std::optional<CommandResult> SimRobot::refuse_if_diverged() const {
  if (diverged_.empty()) return std::nullopt;
  return CommandResult::failure(CommandError::backend_failure, diverged_);
}

CommandResult SimRobot::start_trajectory(const JointTrajectory& trajectory) {
  if (auto r = refuse_if_diverged()) return *r;
  begin(make_trajectory_motion(trajectory, read_joint_state(), settings_));
  return CommandResult::success();
}

CommandResult SimRobot::start_gripper(Side side, GripperAction action) {
  if (auto r = refuse_if_diverged()) return *r;
  const auto k = static_cast<std::size_t>(side);
  const robot::RobotDescription& d = model().description();
  const robot::JointLimits& l = d.joints[*model().joint_index(d.gripper(side).finger_joint)].limits;
  // The finger joint's stroke: upper = open, lower = closed (baxter.json's convention).
  const double to = action == GripperAction::open ? l.upper : l.lower;
  // From where the fingers are, not the last target: opening a grip releases at once.
  begin(make_gripper_motion(side, world_.robot_positions().gripper[k], to, settings_));
  return CommandResult::success();
}

CommandResult SimRobot::start_head_pan(double angle) {
  if (auto r = refuse_if_diverged()) return *r;
  begin(make_head_motion(world_.robot_positions().head_pan, angle, settings_));
  return CommandResult::success();
}

CommandResult SimRobot::wait_for_command(double timeout_s) {
  const double until = world_.time() + timeout_s;
  // Half a step of slack so that rounding never costs a whole extra step.
  try {
    while (motion_ && world_.time() + world_.timestep() / 2 < until) step();
  } catch (const std::runtime_error&) {
    // The contract reports failures as results: step() has recorded it as the command's.
    return status_.result;
  }
  if (motion_) {
    return CommandResult::failure(CommandError::timeout,
                                  std::string(to_string(status_.kind)) + " still running");
  }
  return status_.result;
}

void SimRobot::halt() {
  hold_here(read_joint_state(), targets_);
  if (motion_) finish(CommandResult::failure(CommandError::stopped, "stop() was called"));
}

}  // namespace slamm::hardware
