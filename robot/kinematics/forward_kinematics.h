// Forward kinematics along the URDF chain: fixed origin transforms, then the rotation about
// each joint's axis. Every pose is in the model's base frame (Baxter: base = torso).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "robot/kinematics/robot_model.h"

namespace slamm::robot {

struct ArmFrames {
  std::array<Eigen::Isometry3d, kArmDof> links;  // child link of each joint
  Eigen::Isometry3d hand;                        // what baxter.md's published FK refers to
  Eigen::Isometry3d endpoint;                    // the gripper's tool frame
};

ArmFrames arm_frames(const ArmModel& arm, const JointVector& q);
// Pose of a tool given in the last link's frame (e.g. arm.endpoint, arm.hand).
Eigen::Isometry3d tool_pose(const ArmModel& arm, const JointVector& q,
                            const Eigen::Isometry3d& tool);
inline Eigen::Isometry3d endpoint_pose(const ArmModel& arm, const JointVector& q) {
  return tool_pose(arm, q, arm.endpoint);
}
inline Eigen::Isometry3d hand_pose(const ArmModel& arm, const JointVector& q) {
  return tool_pose(arm, q, arm.hand);
}

// The head camera at a pan angle: the URDF's frame, and the optical frame (x right, y down,
// z forward) that camera-to-world poses use.
Eigen::Isometry3d head_camera_pose(const HeadModel& head, double pan);
Eigen::Isometry3d head_camera_optical_pose(const HeadModel& head, double pan);
// The RGB-D sensor on the head (optical axes), base frame: the camera slamm's images come
// from - the simulator renders from it, the planner shows grasped objects to it.
Eigen::Isometry3d head_rgbd_pose(const HeadModel& head, double pan);

// Every joint the robot can move, as the hardware reports it.
struct RobotState {
  JointVector left = JointVector::Zero(), right = JointVector::Zero();
  double head_pan = 0;
  std::array<double, 2> gripper{0, 0};  // finger joint position (m) per Side; 0 = closed
};

// a + f (b - a), joint by joint.
RobotState interpolate(const RobotState& a, const RobotState& b, double f);

// Pose of every link (indexed as description().links) through the whole tree; mimic joints
// follow their masters, movable joints outside the arms, head and grippers stay at 0.
std::vector<Eigen::Isometry3d> link_poses(const RobotModel& model, const RobotState& state);

}  // namespace slamm::robot
