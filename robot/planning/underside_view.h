// The underside of a grasped object shown to the head camera. The view trajectory
// (view_trajectory.h) turns the object about the gripper's axis and tilts it, but a hand that
// holds it from above stays between the camera and the top half of its turn, and the arm cannot
// tilt the object far enough at the view's hold point for its underside to face the camera: the
// line of sight stays within 97 deg of the underside's direction (default scene's figure). Here
// the object is turned upside down, the gripper pointing back towards the head from beyond the
// object, at whichever hold point near the view's the arm reaches: a search over
// hold points, the angle between the underside and the line of sight, and the spin about it,
// by IK from several starts, each pose checked for collisions and for the arm's links hiding
// the object from the camera.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <vector>

#include "robot/planning/collision_checker.h"
#include "robot/planning/view_trajectory.h"

namespace slamm::planning {

struct UndersideOptions {
  double max_facing_deg = 35;  // the underside's direction this far from the line of sight at most
  double facing_step_deg = 17.5;
  double spin_step_deg = 30;   // about the underside's direction
  // A link's origin nearer the camera than the object and within this of the sight line
  // (m, at the object's distance, plus the object's half size) hides it.
  double link_radius = 0.07;
  int ik_starts = 4;           // per pose: the end of the spin, neutral, then random
  // Keyframes around the pose found, tilting the underside by this either way across the line
  // of sight, so that the camera sees the underside's rim as well as its middle.
  double sweep_deg = 20;
  double turn_step_deg = 15;  // between the keyframes that turn the object in place
  std::uint32_t seed = 1;
};

struct UndersideView {
  // From q_from (excluded): the object turned in place onto the pose found (its hold point and
  // orientation interpolated, every step motion-checked), then the sweep's keyframes that were
  // reached.
  std::vector<JointVector> path;
  int turn_keyframes = 0;  // of the path, up to and with the pose found
  Eigen::Vector3d hold_point = Eigen::Vector3d::Zero();  // base frame
  double facing_deg = 0;  // between the underside's direction and the line of sight
};

// `q_from`: the arm's configuration before (the end of the view); T_endpoint_object: where the
// object sits in the endpoint frame; `object_radius`: half the object's largest extent. Nothing
// when no pose is reachable.
std::optional<UndersideView> underside_view(const CollisionChecker& carrying, const JointVector& q_from,
                                            const Eigen::Isometry3d& T_endpoint_object,
                                            const Eigen::Isometry3d& T_base_camera, double object_radius,
                                            const ViewOptions& view, const UndersideOptions& options = {});

}  // namespace slamm::planning
