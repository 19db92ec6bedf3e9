// Collision-free joint-space motion of one arm with OMPL: RRT-Connect from the start to the
// goal configuration under the stage's collision checker, then OMPL's path simplification
// (shortcutting, vertex reduction) within a time budget. OMPL stays inside the .cpp, and no
// exception from it leaves this function: every failure is a status.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "robot/planning/collision_checker.h"

namespace slamm::planning {

struct JointPlanOptions {
  double time_limit_s = 1.0;     // RRT-Connect
  double simplify_time_s = 0.2;  // path simplification
};

struct JointPlanResult {
  enum class Status { ok, start_invalid, goal_invalid, timeout, planner_error };
  Status status = Status::ok;
  std::vector<JointVector> path;  // start first, goal last; every edge checked by the checker
  std::string detail;
  double planning_ms = 0, simplify_ms = 0;
  bool used_ompl = false;  // false when the straight line was already free
  bool ok() const noexcept { return status == Status::ok; }
};

// Silences OMPL's informational console output (process-wide: OMPL's log is global).
void quiet_ompl_logging();
// Seeds OMPL's random numbers (process-wide, and only effective before OMPL first draws one):
// plans then repeat, as long as no RRT-Connect call runs into its time limit.
void seed_ompl(std::uint32_t seed);

JointPlanResult plan_joint_path(const CollisionChecker& checker, const JointVector& start,
                                const JointVector& goal, const JointPlanOptions& options = {});

}  // namespace slamm::planning
