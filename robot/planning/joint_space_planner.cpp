#include "robot/planning/joint_space_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <exception>
#include <memory>

namespace slamm::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

JointVector to_joints(const ob::State* s) {
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  JointVector q;
  for (int i = 0; i < robot::kArmDof; ++i) q[i] = v[i];
  return q;
}

void from_joints(const JointVector& q, ob::State* s) {
  double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  for (int i = 0; i < robot::kArmDof; ++i) v[i] = q[i];
}

// OMPL's discrete validator steps by a fraction of the space's extent in the Euclidean joint
// metric; ours steps so that no point of the arm moves more than the stage's step, which is
// what the margin argument (in-between clearance >= margin - step/2) needs.
class ArmMotionValidator : public ob::MotionValidator {
 public:
  ArmMotionValidator(const ob::SpaceInformationPtr& si, const CollisionChecker& checker)
      : ob::MotionValidator(si), checker_(checker) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = checker_.motion_valid(to_joints(s1), to_joints(s2));  // s2 included
    (ok ? valid_ : invalid_)++;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const JointVector a = to_joints(s1), b = to_joints(s2);
    const int n = checker_.motion_steps(a, b);
    for (int i = 1; i <= n; ++i) {
      if (!checker_.valid(a + (b - a) * (static_cast<double>(i) / n))) {
        last_valid.second = static_cast<double>(i - 1) / n;
        if (last_valid.first)
          si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
        invalid_++;
        return false;
      }
    }
    valid_++;
    return true;
  }

 private:
  const CollisionChecker& checker_;
};

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

void quiet_ompl_logging() { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }

void seed_ompl(std::uint32_t seed) { ompl::RNG::setSeed(seed); }

JointPlanResult plan_joint_path(const CollisionChecker& checker, const JointVector& start,
                                const JointVector& goal, const JointPlanOptions& options) {
  JointPlanResult out;
  if (const auto c = checker.first_contact(start)) {
    out.status = JointPlanResult::Status::start_invalid;
    out.detail = "start: " + c->a + " - " + c->b;
    return out;
  }
  if (const auto c = checker.first_contact(goal)) {
    out.status = JointPlanResult::Status::goal_invalid;
    out.detail = "goal: " + c->a + " - " + c->b;
    return out;
  }
  const auto t0 = std::chrono::steady_clock::now();
  if (checker.motion_valid(start, goal)) {
    out.path = {start, goal};
    out.planning_ms = ms_since(t0);
    return out;
  }
  out.used_ompl = true;
  try {
    const robot::ArmModel& arm = checker.arm_model();
    auto space = std::make_shared<ob::RealVectorStateSpace>(robot::kArmDof);
    ob::RealVectorBounds limits(robot::kArmDof);
    for (int i = 0; i < robot::kArmDof; ++i) {
      limits.setLow(static_cast<unsigned>(i), arm.lower[i]);
      limits.setHigh(static_cast<unsigned>(i), arm.upper[i]);
    }
    space->setBounds(limits);
    og::SimpleSetup setup(space);
    const ob::SpaceInformationPtr si = setup.getSpaceInformation();
    setup.setStateValidityChecker(
        [&checker](const ob::State* s) { return checker.valid(to_joints(s)); });
    si->setMotionValidator(std::make_shared<ArmMotionValidator>(si, checker));
    ob::ScopedState<> a(space), b(space);
    from_joints(start, a.get());
    from_joints(goal, b.get());
    setup.setStartAndGoalStates(a, b);
    setup.setPlanner(std::make_shared<og::RRTConnect>(si));
    setup.setup();
    const ob::PlannerStatus status = setup.solve(options.time_limit_s);
    out.planning_ms = ms_since(t0);
    if (status != ob::PlannerStatus::EXACT_SOLUTION) {
      out.status = JointPlanResult::Status::timeout;
      out.detail = std::string("RRT-Connect: ") + status.asString() + " after " +
                   std::to_string(static_cast<int>(out.planning_ms)) + " ms";
      return out;
    }
    // Shortcutting and vertex reduction only, each pass bounded: OMPL's simplify() also runs
    // B-spline smoothing and repair passes at least once whatever its time budget (seconds
    // with dense motion checks), and smoothing adds vertices where the timing stops.
    const auto t1 = std::chrono::steady_clock::now();
    og::PathGeometric& path = setup.getSolutionPath();
    og::PathSimplifier simplifier(si);
    simplifier.reduceVertices(path);
    for (int pass = 0; pass < 3 && ms_since(t1) < 1e3 * options.simplify_time_s; ++pass) {
      if (!simplifier.shortcutPath(path)) break;
      simplifier.reduceVertices(path);
    }
    out.simplify_ms = ms_since(t1);
    for (unsigned i = 0; i < path.getStateCount(); ++i)
      out.path.push_back(to_joints(path.getState(i)));
  } catch (const std::exception& e) {
    out.status = JointPlanResult::Status::planner_error;
    out.detail = std::string("OMPL: ") + e.what();
    out.path.clear();
  }
  return out;
}

}  // namespace slamm::planning
