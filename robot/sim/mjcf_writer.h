// A Scene as a MuJoCo model (MJCF XML text), generated in memory: the floor and table as static
// geometry, each object as a free body with its mass and friction, and the robot with its
// position-servoed joints (robot_mjcf.h). Decals are texture only and never appear here.
#pragma once

#include <Eigen/Core>
#include <string>

#include "robot/kinematics/robot_model.h"
#include "robot/sim/robot_mjcf.h"
#include "robot/sim/scene.h"

namespace slamm::sim {

struct PhysicsOptions {
  // Fixed step: 2 ms keeps MuJoCo's soft contacts stiff enough for mm-stable resting objects;
  // the 20 FPS camera sees one frame every 25 steps.
  double timestep = 0.002;
  RobotPhysicsOptions robot;
};

// Model element names, so that the physics world and tests find bodies without string rules of
// their own.
std::string object_body_name(const std::string& object_name);  // "object/<name>"
inline constexpr const char* kFloorGeomName = "floor";

// The robot stands at scene.T_world_torso (its base frame is the torso frame).
std::string scene_to_mjcf(const Scene& scene, const robot::RobotModel& robot,
                          const PhysicsOptions& options);

}  // namespace slamm::sim
