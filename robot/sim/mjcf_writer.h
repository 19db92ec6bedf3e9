// A Scene as a MuJoCo model (MJCF XML text), generated in memory: the floor and table as static
// geometry, each object as a free body with its mass and friction, and the poke probe as a
// mocap body. Decals are texture only and never appear here.
#pragma once

#include <Eigen/Core>
#include <string>

#include "robot/sim/scene.h"

namespace slamm::sim {

// The kinematic poke probe: a STAND-IN for the Baxter fingertip until the arms join the
// physics model. A vertical capsule the size of one standard narrow gripper finger (0.075 m
// long, 0.01725 m wide: ../shared/reference/baxter.md section 2), driven as a mocap body: it
// goes exactly where it is told, pushes objects with unlimited force and feels nothing. Its
// reference point is the fingertip, the centre of the capsule's lower end cap.
struct ProbeOptions {
  double radius = 0.009;
  double length = 0.075;  // end to end, vertical
  double friction = 0.3;
  // Where it waits between pokes: under the floor, out of every object's and camera's way
  // (static geometry never collides with it).
  Eigen::Vector3d park_position{0, 0, -1};
};

struct PhysicsOptions {
  // Fixed step: 2 ms keeps MuJoCo's soft contacts stiff enough for mm-stable resting objects;
  // the 20 FPS camera sees one frame every 25 steps.
  double timestep = 0.002;
  ProbeOptions probe;
};

// Model element names, so that the physics world and tests find bodies without string rules of
// their own.
std::string object_body_name(const std::string& object_name);  // "object/<name>"
inline constexpr const char* kProbeBodyName = "probe";
inline constexpr const char* kFloorGeomName = "floor";

std::string scene_to_mjcf(const Scene& scene, const PhysicsOptions& options);

}  // namespace slamm::sim
