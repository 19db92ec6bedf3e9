// Internal to the manipulation planner: the state of one plan() call for one arm (the scene,
// the target, the rules each stage is checked under, the tally of why candidates failed),
// and the steps every candidate uses - IK with several starts, straight lines, transits.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "robot/planning/manipulation_planner.h"
#include "robot/planning/target_box.h"

namespace slamm::planning {

// Why candidates failed, for the typed failure when none succeeds.
struct Tally {
  bool reachable = false;  // some arm could reach the object at all
  int candidates = 0, no_ik = 0, in_collision = 0, timeouts = 0, errors = 0;
  int not_across = 0;  // grasps skipped: they close too near an earlier grasp (GraspRequest)
  std::string last_contact, last_error;
  FailureReason reason() const;
  std::string summary() const;
};

struct ArmContext {
  const ManipulationPlanner& planner;
  const PlanningScene& scene;
  const Obstacle& target;
  const TargetBox& box;
  robot::Side side;
  robot::RobotState current;
  Eigen::Isometry3d T_base_camera;
  double transit_margin = 0, self_margin = 0;  // may be below the options' near a tight start
  double workspace_margin = 0;                  // likewise
  std::mt19937 rng;
  Tally& tally;
  PlanTimings& timings;
  int& transit_budget;

  const PlannerOptions& options() const { return planner.options(); }
  const robot::ArmModel& arm() const;
  JointVector q_current() const;
  StageRules rules(double margin, double gripper) const;
  CollisionChecker checker(const StageRules& rules, bool with_target) const;

  // A collision-free IK solution for the endpoint pose, trying the current configuration,
  // the neutral one, then random starts; tallies the failures.
  std::optional<JointVector> solve(const CollisionChecker& checker, const Eigen::Isometry3d& pose);
  // The straight line from q to goal; tallies a failure.
  std::optional<std::vector<JointVector>> line(const CollisionChecker& checker,
                                               const JointVector& q, const Eigen::Isometry3d& goal);
  // A joint-space path (OMPL if the straight one collides), within the call budget.
  std::optional<std::vector<JointVector>> transit(const CollisionChecker& checker,
                                                  const JointVector& a, const JointVector& b);
};

// A complete untimed plan for one candidate, or nothing (the reason is in the tally).
// Of the request, put_back and show_underside (closing_across chose the candidates).
std::optional<ManipulationPlan> plan_grasp(ArmContext& ctx, const GraspCandidate& grasp, const GraspRequest& request);
std::optional<ManipulationPlan> plan_poke(ArmContext& ctx, const PokeCandidate& poke);

}  // namespace slamm::planning
