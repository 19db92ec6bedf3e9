// The simulated backend's running commands, one class each: every physics step the running
// motion turns the command into servo targets (sim::RobotTargets) and says when the command
// has ended and how. A real backend would send the same commands to Baxter's controllers
// instead; this is the part the simulator has to do itself.
#pragma once

#include <memory>
#include <optional>

#include "robot/hardware/command_result.h"
#include "robot/hardware/joint_trajectory.h"
#include "robot/hardware/robot_interface.h"
#include "robot/sim/robot_joints.h"

namespace slamm::hardware {

// How the simulated controllers decide that a command has ended. Modelled on
// FollowJointTrajectory's goal and path tolerances and on Baxter's gripper and head, which
// report done when they stop moving.
struct SimMotionSettings {
  double goal_tolerance = 0.01;   // rad, every joint, after the last waypoint
  double settle_velocity = 0.02;  // rad/s: a joint slower than this has stopped
  double goal_time = 1.0;         // s after the last waypoint to get there
  // The arm is halted and the command fails once any joint lags the trajectory by this much:
  // the arm is blocked (it hit something), and pushing harder is not the answer. Free motion
  // lags about 1 mrad, a poke a few.
  double path_tolerance = 0.1;             // rad
  double gripper_speed = 0.05;             // m/s of each finger's target while opening or closing
  double gripper_settle_velocity = 0.002;  // m/s
  double gripper_timeout = 2.0;            // s
  double head_speed = 0.8;                 // rad/s of the pan target (the joint's limit is 1.0)
  double head_tolerance = 0.01;            // rad
  double head_timeout = 5.0;               // s
  int settle_steps = 10;                   // consecutive still steps that count as stopped
};

class SimMotion {
 public:
  virtual ~SimMotion() = default;
  virtual CommandKind kind() const = 0;
  // Writes the targets for the physics step that starts `elapsed` seconds after the command
  // started; returns the command's result once it has ended (the targets then hold
  // the robot still).
  virtual std::optional<CommandResult> update(double elapsed, const JointState& measured,
                                              sim::RobotTargets& targets) = 0;
};

std::unique_ptr<SimMotion> make_trajectory_motion(const JointTrajectory& trajectory,
                                                  const JointState& start,
                                                  const SimMotionSettings& settings);
// `from` and `to`: finger joint positions (m); the mimic finger follows in the physics world.
std::unique_ptr<SimMotion> make_gripper_motion(Side side, double from, double to,
                                               const SimMotionSettings& settings);
std::unique_ptr<SimMotion> make_head_motion(double from, double to,
                                            const SimMotionSettings& settings);

// Targets that hold arms and head where they are now, at rest; gripper targets unchanged.
void hold_here(const JointState& measured, sim::RobotTargets& targets);

}  // namespace slamm::hardware
