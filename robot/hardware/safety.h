// The safety layer every backend shares (robot_interface.h runs it before a backend sees a
// command): a trajectory is checked whole before anything moves - finite numbers, increasing
// times, a start where the arm is, joint position limits, the peak joint velocities of the
// interpolated motion (joint_trajectory.h), and the end effector's path against the workspace
// (above the table top, inside a box). Checks are pure functions
// of the robot model, the limits and the measured state, so they are tested without a robot.
#pragma once

#include <Eigen/Geometry>

#include "robot/hardware/command_result.h"
#include "robot/hardware/joint_trajectory.h"
#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/robot_model.h"
#include "robot/kinematics/workspace.h"

namespace slamm::hardware {

// Where the end effector may go: the planner's definition too (robot/kinematics/workspace.h).
using Workspace = robot::Workspace;

struct SafetyLimits {
  Workspace workspace;
  // Fraction of each joint's velocity limit (the description's) a trajectory may use.
  double velocity_scale = 1.0;
  // A trajectory starts where the arm is: a waypoint at t = 0 must be this close to it (rad).
  // A first waypoint later than t = 0 is reached from wherever the arm is, at a checked speed.
  double start_tolerance = 0.02;
  // The motion between waypoints is checked against the workspace at samples no more than
  // this far apart in any joint (rad): 0.01 rad moves Baxter's endpoint at most ~1.2 cm.
  double check_step = 0.01;
};

// `current`: measured joint positions when the command would start.
CommandResult check_trajectory(const robot::RobotModel& model, const SafetyLimits& limits,
                               const robot::RobotState& current, const JointTrajectory& trajectory);

CommandResult check_head_pan(const robot::RobotModel& model, double target);

}  // namespace slamm::hardware
