// While an arm carries a grasped object, the object moves with the hand: the hand's kinematics
// predict where it is on each frame, held in the fingers as it was when the carrying began, and
// as each frame's guided track (TrackOptions::guided) put it since. Without it the object's
// model lost the figure as the arm lifted it - the arm moves it a few centimetres a frame,
// beyond the silhouette's margin, and the hand hides half of it - and learned nothing of the
// sides the turns showed. The fingers do not hold it fixed: the default scene's figure, held by
// its top, slides up to 9 mm and swings up to 4.6 degrees about their axis while it is turned
// (PlanExecution measures it), and between E's accepted estimates the prediction is off by as
// much; with the simulator's true pose in its place the figure's model was 0.87 mm instead of
// 1.52 (session 22).
#pragma once

#include <optional>

#include "host/core/pose.h"
#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/robot_model.h"

namespace slamm {

class GraspFollower {
 public:
  explicit GraspFollower(const robot::RobotModel& model) : model_(model) {}

  // The object's pose for this frame in `world_from_camera`'s world (SLAM's), or nullopt when no
  // arm holds it (`holding`: RunSession::holding()). `world_from_camera`: the head camera then,
  // `joints`: the robot's state the frame shows; `world_from_object`: the object's model pose
  // now (the first frame of a carry anchors it in the hand).
  std::optional<Pose> predict(std::optional<robot::Side> holding, const Pose& world_from_camera,
                              const robot::RobotState& joints, const Pose& world_from_object);
  // After the frame was learned from: where the model put the object anchors it in the hand.
  void update(const Pose& world_from_object);
  // The direction the fingers closed along, in the object's frame, as the last carry held it
  // (after the hand let go too): a regrasp closes across it (planning::GraspRequest).
  const std::optional<Eigen::Vector3d>& closing_in_object() const noexcept { return closing_in_object_; }

 private:
  const robot::RobotModel& model_;
  Pose world_from_hand_ = Pose::Identity();
  std::optional<Pose> hand_from_object_;
  std::optional<Eigen::Vector3d> closing_in_object_;
};

}  // namespace slamm
