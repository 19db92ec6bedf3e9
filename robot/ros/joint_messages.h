// Conversions between slamm's joint types (robot/hardware) and the ROS messages Baxter speaks:
// sensor_msgs/JointState for measured joints, trajectory_msgs/JointTrajectory for one arm's
// goal of control_msgs/FollowJointTrajectory. Internal to the ROS-facing C++17 libraries: it
// includes ROS's headers.
#pragma once

#include <ros/time.h>
#include <sensor_msgs/JointState.h>
#include <trajectory_msgs/JointTrajectory.h>

#include <optional>
#include <string>
#include <vector>

#include "robot/hardware/robot_interface.h"

namespace slamm::ros1 {

inline const std::string& joint_name(const robot::ArmModel& arm, int i) {
  return arm.joint_names[static_cast<std::size_t>(i)];
}

// One arm's part of a trajectory as Baxter's action takes it: the arm's joint names, and per
// waypoint its time from the start with the positions, velocities and accelerations of the
// motion the contract defines between waypoints (hardware::ArmSpline from `start`, where the
// arm is) - so that a server interpolating those gets the curve the safety layer checked.
trajectory_msgs::JointTrajectory arm_trajectory_to_ros(const robot::ArmModel& arm,
                                                       const std::vector<hardware::ArmWaypoint>& waypoints,
                                                       const robot::JointVector& start);

// The waypoints of one arm's goal, joints matched by name in any order (velocities and
// accelerations are not needed: the contract's spline defines them). nullopt with `why` set
// when a joint of the arm is missing, a name is unknown or repeated, or a point's sizes
// disagree with the names.
std::optional<std::vector<hardware::ArmWaypoint>> arm_trajectory_from_ros(
    const robot::ArmModel& arm, const trajectory_msgs::JointTrajectory& msg, std::string& why);

// Every joint slamm measures, named as in the robot description: both arms, the head pan and
// each gripper's finger joint with its mimic (a real Baxter publishes both fingers).
sensor_msgs::JointState joint_state_to_ros(const robot::RobotModel& model,
                                           const hardware::JointState& state, const ros::Time& stamp);

// Which parts of a RobotState one JointState message set.
struct JointStateParts {
  bool arms[2] = {false, false};  // all seven joints of the arm
  bool head = false;
  bool grippers[2] = {false, false};
};

// Merges the named joints of `msg` into `state` (messages may carry a subset, a real Baxter's
// grippers for instance; names slamm does not know, like torso_t0, are skipped) and returns what
// it set. An empty velocity array leaves velocities as they are. False with `why` set when the
// arrays' sizes disagree or a value is not finite.
bool merge_joint_state(const robot::RobotModel& model, const sensor_msgs::JointState& msg,
                       hardware::JointState& state, JointStateParts& parts, std::string& why);

}  // namespace slamm::ros1
