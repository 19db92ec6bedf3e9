#include "robot/planning/planning_context.h"

#include <chrono>

#include "robot/kinematics/ik.h"
#include "robot/kinematics/sampling.h"

namespace slamm::planning {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

FailureReason Tally::reason() const {
  if (!reachable) return FailureReason::unreachable;
  if (timeouts > 0) return FailureReason::planner_timeout;
  if (errors > 0) return FailureReason::planner_error;
  if (in_collision > 0) return FailureReason::in_collision;
  return FailureReason::no_ik;
}

std::string Tally::summary() const {
  if (!reachable) return "the object is beyond the reach of every arm tried";
  std::string s = std::to_string(candidates) + " candidates: " + std::to_string(no_ik) +
                  " without IK, " + std::to_string(in_collision) + " in collision, " +
                  std::to_string(timeouts) + " planner timeouts, " + std::to_string(errors) +
                  " planner errors";
  if (not_across > 0)
    s += "; " + std::to_string(not_across) + " grasps skipped: they close too near the earlier grasp's direction";
  if (!last_contact.empty()) s += "; last contact: " + last_contact;
  if (!last_error.empty()) s += "; last planner message: " + last_error;
  return s;
}

const robot::ArmModel& ArmContext::arm() const {
  return planner.collision_model().model().arm(side);
}

JointVector ArmContext::q_current() const {
  return side == robot::Side::left ? current.left : current.right;
}

StageRules ArmContext::rules(double margin, double gripper) const {
  StageRules r;
  r.margin = margin;
  r.self_margin = std::min(self_margin, margin);
  r.gripper = gripper;
  r.workspace_margin = workspace_margin;
  // Checks no coarser than the smaller margin (down to 2 mm): in-between states then keep at
  // least half of it.
  r.step_m = std::clamp(std::min(r.margin, r.self_margin), 0.002, 0.01);
  return r;
}

CollisionChecker ArmContext::checker(const StageRules& r, bool with_target) const {
  return CollisionChecker(planner.collision_model(), scene, with_target ? &target : nullptr, side,
                          current, r);
}

std::optional<JointVector> ArmContext::solve(const CollisionChecker& checker,
                                             const Eigen::Isometry3d& pose) {
  const auto t0 = std::chrono::steady_clock::now();
  bool any_solution = false;
  std::optional<JointVector> found;
  for (int i = 0; i < options().ik_seeds && !found; ++i) {
    const JointVector start = i == 0   ? q_current()
                              : i == 1 ? robot::baxter_neutral_configuration()
                                       : robot::random_configuration(arm(), rng);
    robot::IkOptions ik;
    ik.max_attempts = 3;
    ik.seed = static_cast<std::uint32_t>(rng());
    const robot::IkResult r = robot::solve_ik(arm(), pose, start, ik);
    if (!r.solved()) continue;
    any_solution = true;
    if (const auto c = checker.first_contact(r.q)) {
      tally.last_contact = c->a + " - " + c->b;
      continue;
    }
    found = r.q;
  }
  timings.ik_ms += ms_since(t0);
  if (!found) ++(any_solution ? tally.in_collision : tally.no_ik);
  return found;
}

std::optional<std::vector<JointVector>> ArmContext::line(const CollisionChecker& checker,
                                                         const JointVector& q,
                                                         const Eigen::Isometry3d& goal) {
  const auto t0 = std::chrono::steady_clock::now();
  LineResult r = cartesian_line(checker, q, goal, options().line);
  timings.ik_ms += ms_since(t0);
  switch (r.status) {
    case LineResult::Status::ok:
      return std::move(r.path);
    case LineResult::Status::in_collision:
      ++tally.in_collision;
      tally.last_contact = "straight line: " + r.detail;
      break;
    case LineResult::Status::no_ik:
    case LineResult::Status::discontinuous:
      ++tally.no_ik;
      break;
  }
  return std::nullopt;
}

std::optional<std::vector<JointVector>> ArmContext::transit(const CollisionChecker& checker,
                                                            const JointVector& a,
                                                            const JointVector& b) {
  if (transit_budget <= 0) {
    // No RRT-Connect calls left: only the straight joint-space line can still do.
    if (checker.valid(a) && checker.valid(b) && checker.motion_valid(a, b))
      return std::vector<JointVector>{a, b};
    ++tally.timeouts;
    tally.last_error = "RRT-Connect call budget spent";
    return std::nullopt;
  }
  JointPlanResult r = plan_joint_path(checker, a, b, options().joint);
  timings.ompl_ms += r.planning_ms + r.simplify_ms;
  if (r.used_ompl) {
    --transit_budget;
    ++timings.ompl_calls;
  }
  switch (r.status) {
    case JointPlanResult::Status::ok:
      return std::move(r.path);
    case JointPlanResult::Status::start_invalid:
    case JointPlanResult::Status::goal_invalid:
      ++tally.in_collision;
      tally.last_contact = r.detail;
      break;
    case JointPlanResult::Status::timeout:
      ++tally.timeouts;
      tally.last_error = r.detail;
      break;
    case JointPlanResult::Status::planner_error:
      ++tally.errors;
      tally.last_error = r.detail;
      break;
  }
  return std::nullopt;
}

}  // namespace slamm::planning
