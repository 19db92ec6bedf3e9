// The simulated head camera's geometry: its pose in the world at a head pan angle, and its
// intrinsics. The pose is the robot description's RGB-D sensor on the head (head.rgbd_optical,
// the one source: the planner uses it too) with the robot placed as the scene places it, so the
// camera turns with the head; the intrinsics and noise are the scene's.
#pragma once

#include "host/core/intrinsics.h"
#include "robot/kinematics/robot_model.h"
#include "robot/sim/scene.h"

namespace slamm {

// T_world_camera (OpenCV axes: x right, y down, z forward) at head pan `pan` (radians).
sim::Pose head_camera_pose(const sim::Scene& scene, const robot::HeadModel& head, double pan);

Intrinsics camera_intrinsics(const sim::Camera& camera);

}  // namespace slamm
