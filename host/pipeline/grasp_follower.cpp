#include "host/pipeline/grasp_follower.h"

namespace slamm {

std::optional<Pose> GraspFollower::predict(std::optional<robot::Side> holding, const Pose& world_from_camera,
                                           const robot::RobotState& joints, const Pose& world_from_object) {
  if (!holding) {
    hand_from_object_.reset();
    return std::nullopt;
  }
  // The camera's pose in the robot's base frame comes from the head's joint, so the hand is
  // placed in SLAM's world through the camera, whatever SLAM's world is.
  const robot::JointVector& q = *holding == robot::Side::left ? joints.left : joints.right;
  const Pose base_from_camera = robot::head_rgbd_pose(model_.head(), joints.head_pan);
  const Pose base_from_hand = robot::endpoint_pose(model_.arm(*holding), q);
  world_from_hand_ = world_from_camera * base_from_camera.inverse() * base_from_hand;
  if (!hand_from_object_) hand_from_object_ = world_from_hand_.inverse() * world_from_object;
  return world_from_hand_ * *hand_from_object_;
}

void GraspFollower::update(const Pose& world_from_object) {
  if (!hand_from_object_) return;
  hand_from_object_ = world_from_hand_.inverse() * world_from_object;
  // The endpoint's y axis is the fingers' closing axis (planning::gripper_orientation).
  closing_in_object_ = hand_from_object_->linear().transpose() * Eigen::Vector3d::UnitY();
}

}  // namespace slamm
