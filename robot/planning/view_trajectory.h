// The view trajectory of a grasped object (paper section III-B): the object is carried to a
// point in front of the head camera and turned so that the camera sees all of its sides -
// the hand turned aside (square to the line of sight, so that it does not hide the object),
// a sweep about the gripper's axis through the hold point, then tilts towards and away from
// the camera - for about the length of a recording (500 frames at 20 FPS = 25 s). Keyframes are
// solved by IK from the previous one (so the arm stays on one branch); a keyframe that cannot
// be reached without collision is skipped.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "robot/planning/collision_checker.h"

namespace slamm::planning {

struct ViewOptions {
  double distance = 0.80;  // hold point along the camera's optical axis (m)
  // ... and this far to the holding arm's side of it (m): an arm reaching across to the
  // middle raises its elbow into the head when it turns the object.
  double lateral = 0.12;
  double spin_limit_deg = 170;  // the sweep reaches +-this about the gripper's axis
  double spin_step_deg = 45;    // between keyframes
  double aside_step_deg = 8;    // between the keyframes that turn the hand aside
  double tilt_deg = 35;         // towards / away from the camera
  int frames = 500;
  double fps = 20;
  double duration_s() const { return frames / fps; }
};

struct ViewKeyframes {
  Eigen::Vector3d hold_point = Eigen::Vector3d::Zero();  // base frame
  std::vector<JointVector> path;  // q_start, then each reached keyframe (motion-checked)
  int requested = 0, reached = 0;
};

// Where the object is held: `distance` along the camera's optical axis, `lateral` towards the
// arm's side (base frame +y for the left arm).
Eigen::Vector3d hold_point(const Eigen::Isometry3d& T_base_camera, robot::Side arm,
                           const ViewOptions& options);

// The endpoint pose that puts the object's centre at the hold point without turning it
// (the first keyframe: the carry from the lift ends there).
Eigen::Isometry3d view_start_pose(const Eigen::Isometry3d& T_base_object_now,
                                  const Eigen::Isometry3d& T_endpoint_object,
                                  const Eigen::Vector3d& hold_point);

// The sweep about the gripper's axis turns the wrist's last joint (w2): re-solves the view
// start with the object turned about the vertical through the hold point so that w2 sits
// mid-range and the sweep reaches both ways. Returns q_start when no better one is found.
JointVector centre_wrist_roll(const CollisionChecker& carrying, const JointVector& q_start,
                              const Eigen::Isometry3d& T_endpoint_object);

// Keyframes from `q_start`, which holds the object at the hold point (view_start_pose);
// T_endpoint_object is where the object sits in the endpoint frame.
ViewKeyframes view_keyframes(const CollisionChecker& carrying, const JointVector& q_start,
                             const Eigen::Isometry3d& T_endpoint_object,
                             const Eigen::Isometry3d& T_base_camera,
                             const ViewOptions& options = {});

}  // namespace slamm::planning
