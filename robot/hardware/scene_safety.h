// Safety limits for a simulated scene: the workspace is the one the scene's table defines
// (sim::table_workspace, which the planner plans inside too), in the robot's base frame.
#pragma once

#include "robot/hardware/safety.h"
#include "robot/sim/scene.h"

namespace slamm::hardware {

SafetyLimits scene_safety_limits(const sim::Scene& scene);

}  // namespace slamm::hardware
