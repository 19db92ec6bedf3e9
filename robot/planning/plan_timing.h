// Puts a plan's segments on one clock: joint-space motions stop at each vertex, straight
// Cartesian lines run as one profile at the tool speed of their kind, the gripper closes in a
// hold, and the view is slowed to last a whole recording.
#pragma once

#include "robot/planning/manipulation_planner.h"

namespace slamm::planning {

void time_plan(ManipulationPlan& plan, const robot::ArmModel& arm, const TimingLimits& limits,
               const PlannerOptions& options);

}  // namespace slamm::planning
