// Arm motions for the simulated-robot tests, built from slamm_robot's IK: Cartesian straight
// lines of the gripper endpoint, joint-space moves, and their timing. A stand-in for what
// robot/planning will produce (it plans around obstacles; these move blindly).
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "robot/hardware/joint_trajectory.h"
#include "robot/hardware/robot_interface.h"
#include "robot/kinematics/robot_model.h"
#include "robot/sim/scene.h"

namespace slamm::test {

using hardware::ArmWaypoint;
using robot::JointVector;
using robot::Side;

// Gripper endpoint pointing straight down (world -z), fingers opening along world y turned
// by `yaw` (rad) about the vertical, at `position` (world); `tilt` (rad) then leans the
// approach away from Baxter (towards +x), which reaches further.
Eigen::Isometry3d gripper_down(const Eigen::Vector3d& position, double yaw = 0, double tilt = 0);

// Joint positions that move the endpoint in a straight line from where `start` puts it to
// `target` (world poses; the robot base at T_world_base), interpolating the orientation, one
// IK solve every `step` metres seeded by the previous one. nullopt when IK fails anywhere
// or a joint jumps (a branch switch is not a straight line).
std::optional<std::vector<JointVector>> cartesian_line(const robot::ArmModel& arm,
                                                       const sim::Pose& T_world_base,
                                                       const JointVector& start,
                                                       const Eigen::Isometry3d& target,
                                                       double step = 0.005);

// IK for one pose (world), seeded at `seed` with the solver's restarts.
std::optional<JointVector> solve(const robot::ArmModel& arm, const sim::Pose& T_world_base,
                                 const Eigen::Isometry3d& target, const JointVector& seed);

// Appends `path` to `waypoints`, after the last waypoint's time (or 0), starting and ending
// at rest: the path's progress follows smoothstep 3u^2 - 2u^3 in time, slow enough that the
// endpoint never moves faster than `speed` (m/s) nor any joint faster than `joint_fraction` of
// its velocity limit (both averaged over each segment: what the safety layer checks).
void append_smooth(std::vector<ArmWaypoint>& waypoints, const robot::ArmModel& arm,
                   const JointVector& from, const std::vector<JointVector>& path, double speed,
                   double joint_fraction = 0.5);

// A joint-space straight line from `from` to `to` in pieces of at most 0.05 rad (for
// append_smooth with speed = 0: joint limits only).
std::vector<JointVector> joint_line(const JointVector& from, const JointVector& to);

// Sends a trajectory and waits for it (timeout: its duration + 5 s); the result.
hardware::CommandResult run(hardware::RobotInterface& robot,
                            const hardware::JointTrajectory& trajectory);

}  // namespace slamm::test
