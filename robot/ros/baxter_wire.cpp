#include "robot/ros/baxter_wire.h"

namespace slamm::ros1 {

const char* side_name(robot::Side side) { return side == robot::Side::left ? "left" : "right"; }

std::string trajectory_action(robot::Side side) {
  return std::string("/robot/limb/") + side_name(side) + "/follow_joint_trajectory";
}

std::string joint_command_topic(robot::Side side) {
  return std::string("/robot/limb/") + side_name(side) + "/joint_command";
}

std::string endpoint_state_topic(robot::Side side) {
  return std::string("/robot/limb/") + side_name(side) + "/endpoint_state";
}

std::string gripper_command_topic(robot::Side side) {
  return std::string("/robot/end_effector/") + side_name(side) + "_gripper/command";
}

}  // namespace slamm::ros1
