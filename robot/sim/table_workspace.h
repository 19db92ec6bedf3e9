// The end effector's workspace (robot/kinematics/workspace.h) that a table defines: the one
// both the simulated robot's safety limits (robot/hardware/scene_safety.h) and the planning
// scene (robot/planning/planning_scene.h) use, so the planner plans inside what the safety
// layer lets through.
#pragma once

#include "robot/kinematics/workspace.h"
#include "robot/sim/scene.h"

namespace slamm::sim {

// In the robot's base frame (T_world_base: where the base is in the world). Table top from
// the table; box: from the torso's front plane (base x = 0) to 10 cm past the table's far
// edge, 50 cm beyond each of the table's sides (where the arms rest at the neutral pose), and
// from 10 cm below the table top to 1 m above it. Assumes the base stands level (scenes place
// it by position and yaw).
robot::Workspace table_workspace(const Table& table, const Pose& T_world_base);

}  // namespace slamm::sim
