// The simulated head camera's geometry: its pose in the world at a head pan angle, and its
// intrinsics. The scene's camera mount (position and look-at in the torso frame) is the pose at
// pan 0 - calibrated against the robot, as in the paper - and panning turns the mount about the
// head_pan joint's axis, so the camera moves with the head as Baxter's screen camera does.
#pragma once

#include "host/core/intrinsics.h"
#include "robot/kinematics/robot_model.h"
#include "robot/sim/scene.h"

namespace slamm {

// T_world_camera (OpenCV axes: x right, y down, z forward) at head pan `pan` (radians).
sim::Pose head_camera_pose(const sim::Scene& scene, const robot::HeadModel& head, double pan);

Intrinsics camera_intrinsics(const sim::Camera& camera);

}  // namespace slamm
