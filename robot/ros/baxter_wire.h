// Names on a real Baxter's wire (../shared/reference/baxter.md section 4): the topics and the
// action each part of the robot is commanded and read on. The real-robot backend uses them as
// a client, the simulated Baxter as the server, so both always agree.
#pragma once

#include <string>

#include "robot/kinematics/description.h"

namespace slamm::ros1 {

// "left" / "right", as in Baxter's topic names.
const char* side_name(robot::Side side);

inline constexpr const char* kJointStatesTopic = "/robot/joint_states";
inline constexpr const char* kHeadPanTopic = "/robot/head/command_head_pan";
inline constexpr const char* kSuperEnableTopic = "/robot/set_super_enable";
inline constexpr const char* kSuperStopTopic = "/robot/set_super_stop";

// /robot/limb/<side>/follow_joint_trajectory (control_msgs/FollowJointTrajectory).
std::string trajectory_action(robot::Side side);
// /robot/limb/<side>/joint_command (baxter_core_msgs/JointCommand).
std::string joint_command_topic(robot::Side side);
// /robot/limb/<side>/endpoint_state (baxter_core_msgs/EndpointState).
std::string endpoint_state_topic(robot::Side side);
// /robot/end_effector/<side>_gripper/command (baxter_core_msgs/EndEffectorCommand).
std::string gripper_command_topic(robot::Side side);

// The hardware id of Baxter's electric parallel gripper in EndEffectorCommand.id.
inline constexpr unsigned kElectricGripperId = 65664;

}  // namespace slamm::ros1
