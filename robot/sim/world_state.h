// A snapshot of the simulated world for whoever draws it or reasons about it (host's renderer,
// the pipeline's ground truth): time, every object's pose, the robot's joints and the pose of
// each of its links. Plain data; no MuJoCo types.
#pragma once

#include <string>
#include <vector>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/sim/scene.h"

namespace slamm::sim {

struct ObjectState {
  std::string name;
  Pose T_world_object = Pose::Identity();
};

struct WorldState {
  double time = 0;                   // s since the world was built
  std::vector<ObjectState> objects;  // the scene's order
  robot::RobotState joints;          // measured joint positions
  Pose T_world_base = Pose::Identity();
  // Every link of the robot description (its order), from the measured joints through the
  // description's kinematics: the collision shapes placed here are exactly MuJoCo's geoms.
  std::vector<Pose> T_world_links;
};

}  // namespace slamm::sim
