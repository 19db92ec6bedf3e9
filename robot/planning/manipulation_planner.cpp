#include "robot/planning/manipulation_planner.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <numbers>
#include <vector>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/planning/plan_timing.h"
#include "robot/planning/planning_context.h"

namespace slamm::planning {
namespace {

// How far outside its limits a reported joint may be (encoder noise) before the state is
// rejected instead of clamped.
constexpr double kLimitSlack = 0.01;  // rad

bool finite_state(const robot::RobotState& s) {
  return s.left.allFinite() && s.right.allFinite() && std::isfinite(s.head_pan) &&
         std::isfinite(s.gripper[0]) && std::isfinite(s.gripper[1]);
}

bool is_rigid(const Eigen::Isometry3d& t) {
  if (!t.matrix().allFinite()) return false;
  const Eigen::Matrix3d r = t.linear();
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
         r.determinant() > 0;
}

// The farthest any endpoint can be from the arm's first joint (s0 axis at the mount):
// every link length in a line.
double arm_reach(const robot::ArmModel& arm) {
  double r = arm.endpoint.translation().norm();
  for (std::size_t i = 1; i < robot::kArmDof; ++i) r += arm.origins[i].translation().norm();
  return r;
}

Eigen::Vector3d shoulder(const robot::ArmModel& arm) {
  return (arm.mount * arm.origins[0]).translation();
}

std::optional<PlanFailure> check_input(const robot::RobotModel& model, const PlanRequest& r,
                                       robot::RobotState& clamped) {
  const auto bad = [](std::string d) {
    return PlanFailure{FailureReason::invalid_input, std::move(d)};
  };
  if (!is_rigid(r.target.T_world_object)) return bad("target pose is not a finite rigid transform");
  if (!r.target.extents.allFinite() || (r.target.extents.array() <= 0).any())
    return bad("target extents must be finite and positive");
  if (!finite_state(r.current)) return bad("current robot state is not finite");
  if (r.T_world_camera && !is_rigid(*r.T_world_camera)) return bad("camera pose is not rigid");
  if (r.grasp.closing_across && !(r.grasp.closing_across->allFinite() && r.grasp.closing_across->norm() > 1e-9))
    return bad("the earlier grasp's closing direction is not a finite non-zero vector");
  clamped = r.current;
  for (robot::Side s : robot::kSides) {
    const robot::ArmModel& arm = model.arm(s);
    JointVector& q = s == robot::Side::left ? clamped.left : clamped.right;
    if ((q.array() < arm.lower.array() - kLimitSlack).any() ||
        (q.array() > arm.upper.array() + kLimitSlack).any())
      return bad(std::string(robot::to_string(s)) + " arm is outside its joint limits");
    q = q.cwiseMax(arm.lower).cwiseMin(arm.upper);
  }
  return std::nullopt;
}

// Whether the candidate's fingers close far enough from an earlier grasp's (GraspRequest).
bool across(const GraspCandidate& g, const GraspRequest& r, const Eigen::Isometry3d& T_base_world) {
  if (!r.closing_across) return true;
  const Eigen::Vector3d before = (T_base_world.linear() * *r.closing_across).normalized();
  return std::abs(g.grasp.linear().col(1).dot(before)) <= std::cos(r.min_angle_deg * std::numbers::pi / 180);
}

}  // namespace

ManipulationPlanner::ManipulationPlanner(const robot::RobotModel& model, PlannerOptions options)
    : model_(model), robot_(model), options_(std::move(options)) {}

TimingLimits ManipulationPlanner::timing_limits(robot::Side side) const {
  const robot::ArmModel& arm = model_.arm(side);
  const JointVector v = arm.max_velocity * options_.velocity_scale;
  return {v, v / options_.acceleration_time};
}

PlanOutcome ManipulationPlanner::plan(const PlanningScene& scene,
                                      const PlanRequest& request) const {
  const auto t0 = std::chrono::steady_clock::now();
  robot::RobotState current;
  if (auto failure = check_input(model_, request, current)) return *failure;
  try {
    const Eigen::Isometry3d T_base_world = scene.T_world_base.inverse();
    const TargetBox box = target_box(request.target, T_base_world);
    Obstacle target = obstacle_from_estimate(request.target, T_base_world);
    target.name = request.target.name.empty() ? "target" : request.target.name;
    const Eigen::Isometry3d T_base_camera =
        request.T_world_camera ? T_base_world * *request.T_world_camera
                               : robot::head_rgbd_pose(model_.head(), current.head_pan);
    const double table_z = scene.table.T_base_top.translation().z();

    std::vector<robot::Side> arms;
    if (request.arm) {
      arms.push_back(*request.arm);
    } else {
      const bool left_first = box.centre().y() >= 0;
      arms = {left_first ? robot::Side::left : robot::Side::right,
              left_first ? robot::Side::right : robot::Side::left};
    }
    Tally tally;
    PlanTimings timings;
    int budget = options_.max_transit_plans;
    const double target_radius = request.target.extents.norm() / 2;
    // Grasps on every arm first, then pokes: a grasp teaches more (all sides of the object).
    for (const bool grasping : {true, false}) {
      if (grasping && !request.allow_grasp) continue;
      for (robot::Side side : arms) {
        const robot::ArmModel& arm = model_.arm(side);
        if ((box.centre() - shoulder(arm)).norm() - target_radius > arm_reach(arm)) continue;
        tally.reachable = true;
        ArmContext ctx{*this,
                       scene,
                       target,
                       box,
                       side,
                       current,
                       T_base_camera,
                       options_.transit_margin,
                       options_.self_margin,
                       options_.workspace_margin,
                       std::mt19937(options_.seed),
                       tally,
                       timings,
                       budget};
        // A start closer than the margins (e.g. right after a poke) would make every transit
        // fail at its first state: plan from it with what clearance it has.
        StageRules strict_rules =
            ctx.rules(1e-9, current.gripper[static_cast<std::size_t>(side)]);
        strict_rules.workspace_margin = 0;
        const CollisionChecker strict = ctx.checker(strict_rules, true);
        const Contact worst = strict.worst_pair(ctx.q_current());
        if (worst.distance < 0) {
          ++tally.in_collision;
          tally.last_contact = "start state: " + worst.a + " - " + worst.b;
          continue;
        }
        // An endpoint outside the workspace cannot start any motion the safety layer passes.
        const double inside = strict.workspace_clearance(ctx.q_current());
        if (inside < 0) {
          ++tally.in_collision;
          tally.last_contact = "start state: endpoint outside the workspace";
          continue;
        }
        if (inside < ctx.workspace_margin) ctx.workspace_margin = inside / 2;
        if (worst.distance < ctx.transit_margin)
          ctx.transit_margin = std::max(1e-4, worst.distance / 2);
        if (worst.distance < ctx.self_margin) ctx.self_margin = std::max(1e-4, worst.distance / 2);

        std::optional<ManipulationPlan> plan;
        if (grasping) {
          const auto gripper = gripper_geometry(robot_, side);
          for (const GraspCandidate& g :
               generate_grasps(box, gripper, table_z, shoulder(arm), options_.grasp)) {
            if (!across(g, request.grasp, T_base_world)) {
              ++tally.not_across;
              continue;
            }
            if ((plan = plan_grasp(ctx, g, request.grasp))) break;
          }
        } else {
          const auto gripper = gripper_geometry(robot_, side);
          for (const PokeCandidate& p : generate_pokes(box, scene, gripper, options_.poke)) {
            if ((plan = plan_poke(ctx, p))) break;
          }
        }
        if (!plan) continue;
        plan->object = target.name;
        time_plan(*plan, arm, timing_limits(side), options_);
        timings.candidates_tried = tally.candidates;
        timings.search = tally.summary();
        timings.total_ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        plan->timings = timings;
        return *std::move(plan);
      }
    }
    return PlanFailure{tally.reason(), tally.summary()};
  } catch (const std::exception& e) {
    // Nothing here is expected to throw (OMPL's exceptions are caught where it runs); a
    // bad_alloc or the like still becomes a failure, not an exception out of the planner.
    return PlanFailure{FailureReason::planner_error, e.what()};
  }
}

}  // namespace slamm::planning
