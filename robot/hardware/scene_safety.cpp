#include "robot/hardware/scene_safety.h"

#include "robot/sim/table_workspace.h"

namespace slamm::hardware {

SafetyLimits scene_safety_limits(const sim::Scene& scene) {
  SafetyLimits limits;
  limits.workspace = sim::table_workspace(scene.table, scene.T_world_torso);
  return limits;
}

}  // namespace slamm::hardware
