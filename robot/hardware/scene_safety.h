// Safety limits for a simulated scene: the workspace follows the scene's table, expressed in
// the robot's base frame (where the safety layer works).
#pragma once

#include "robot/hardware/safety.h"
#include "robot/sim/scene.h"

namespace slamm::hardware {

// Table top from the scene; box: from the torso's front plane (base x = 0) to 10 cm past the
// table's far edge, 50 cm beyond each of the table's sides (where the arms rest at the
// neutral pose), and from 10 cm below the table top to 1 m above it. Assumes the torso stands
// level (scenes place it by position and yaw).
SafetyLimits scene_safety_limits(const sim::Scene& scene);

}  // namespace slamm::hardware
