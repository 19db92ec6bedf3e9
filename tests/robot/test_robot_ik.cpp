// Damped-least-squares IK: 1000 reachable random poses per arm solved within 1 mm and 0.5 deg
// (at least 99 %), every answer within the joint limits, the same answer for the same seed,
// and typed failures for unreachable and invalid targets.
#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/ik.h"
#include "robot/kinematics/ik_bench.h"
#include "robot/kinematics/robot_model.h"
#include "robot/kinematics/sampling.h"
#include "robot/kinematics/transforms.h"
#include "tests/support/random.h"

namespace slamm::robot {
namespace {

constexpr double kPositionTolerance = 1e-3;                             // m
constexpr double kOrientationTolerance = 0.5 * std::numbers::pi / 180;  // rad

TEST(RobotIk, SolvesThousandReachablePosesPerArmWithinLimits) {
  std::mt19937 rng(test::fresh_seed());
  const RobotModel m = baxter_model();
  for (Side s : kSides) {
    const ArmModel& arm = m.arm(s);
    int solved = 0, outside = 0;
    double worst_p = 0, worst_o = 0, iterations = 0;
    const int n = 1000;
    for (int i = 0; i < n; ++i) {
      // Reachable by construction: the endpoint pose of a random in-limit configuration.
      const Eigen::Isometry3d target = endpoint_pose(arm, random_configuration(arm, rng));
      IkOptions o;
      o.seed = static_cast<std::uint32_t>(rng());
      const IkResult r = solve_ik(arm, target, baxter_neutral_configuration(), o);
      iterations += r.iterations;
      if (!within_limits(arm, r.q)) ++outside;
      // Judge by forward kinematics, not by the solver's own report.
      const Eigen::Isometry3d reached = endpoint_pose(arm, r.q);
      const double ep = (reached.translation() - target.translation()).norm();
      const double eo = rotation_distance(reached.linear(), target.linear());
      EXPECT_NEAR(ep, r.position_error, 1e-9);
      EXPECT_NEAR(eo, r.orientation_error, 1e-6);
      if (r.solved() && ep <= kPositionTolerance && eo <= kOrientationTolerance) {
        ++solved;
        worst_p = std::max(worst_p, ep);
        worst_o = std::max(worst_o, eo);
      }
    }
    std::printf(
        "[ measure  ] %s arm: %d/%d solved within 1 mm and 0.5 deg (worst %.3f mm, %.4f deg), %.1f "
        "iterations per solve\n",
        to_string(s), solved, n, 1e3 * worst_p, worst_o * 180 / std::numbers::pi, iterations / n);
    EXPECT_GE(solved, 990) << to_string(s);
    EXPECT_EQ(outside, 0) << to_string(s);
  }
}

TEST(RobotIk, SameSeedGivesTheSameAnswer) {
  std::mt19937 rng(test::fresh_seed());
  const RobotModel m = baxter_model();
  const ArmModel& arm = m.arm(Side::right);
  for (int i = 0; i < 20; ++i) {
    const Eigen::Isometry3d target = endpoint_pose(arm, random_configuration(arm, rng));
    const JointVector start = random_configuration(arm, rng);
    IkOptions o;
    o.seed = static_cast<std::uint32_t>(rng());
    o.max_iterations = 15;  // force restarts, where the seed matters
    const IkResult a = solve_ik(arm, target, start, o);
    const IkResult b = solve_ik(arm, target, start, o);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.q, b.q);
    EXPECT_EQ(a.iterations, b.iterations);
    EXPECT_EQ(a.attempts, b.attempts);
  }
}

TEST(RobotIk, StartAtTheSolutionReturnsItAtOnce) {
  std::mt19937 rng(test::fresh_seed());
  const RobotModel m = baxter_model();
  const ArmModel& arm = m.arm(Side::left);
  const JointVector q = random_configuration(arm, rng);
  const IkResult r = solve_ik(arm, endpoint_pose(arm, q), q);
  EXPECT_TRUE(r.solved());
  EXPECT_EQ(r.iterations, 1);
  EXPECT_EQ(r.q, q);
}

TEST(RobotIk, OtherToolFramesAndStartsOutsideTheLimits) {
  std::mt19937 rng(test::fresh_seed());
  const RobotModel m = baxter_model();
  const ArmModel& arm = m.arm(Side::left);
  IkOptions o;
  o.tool = arm.hand;
  const Eigen::Isometry3d target = hand_pose(arm, random_configuration(arm, rng));
  const IkResult r = solve_ik(arm, target, JointVector::Constant(10.0), o);  // clamped first
  EXPECT_TRUE(r.solved()) << to_string(r.status);
  EXPECT_TRUE(within_limits(arm, r.q));
  EXPECT_LT((hand_pose(arm, r.q).translation() - target.translation()).norm(),
            o.position_tolerance * 1.0001);
}

TEST(RobotIk, UnreachableTargetReportsTheClosestConfiguration) {
  const RobotModel m = baxter_model();
  const ArmModel& arm = m.arm(Side::left);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.5, 0.5, 0.2);  // beyond the arm's ~1.3 m reach
  IkOptions o;
  o.max_attempts = 5;
  const IkResult r = solve_ik(arm, far, baxter_neutral_configuration(), o);
  EXPECT_EQ(r.status, IkStatus::not_converged);
  EXPECT_STREQ(to_string(r.status), "not converged");
  EXPECT_EQ(r.attempts, 5);
  EXPECT_TRUE(within_limits(arm, r.q));
  EXPECT_GT(r.position_error, 0.5);
  EXPECT_NEAR(r.position_error, (endpoint_pose(arm, r.q).translation() - far.translation()).norm(),
              1e-9);
}

TEST(RobotIk, InvalidInputIsRejectedWithoutIterating) {
  const RobotModel m = baxter_model();
  const ArmModel& arm = m.arm(Side::left);
  const JointVector start = baxter_neutral_configuration();
  Eigen::Isometry3d nan_target = endpoint_pose(arm, start);
  nan_target.translation().x() = std::numeric_limits<double>::quiet_NaN();
  Eigen::Isometry3d sheared = endpoint_pose(arm, start);
  sheared.linear()(0, 1) += 0.1;
  JointVector nan_start = start;
  nan_start[3] = std::numeric_limits<double>::infinity();
  for (const auto& [target, q0] : {std::pair{nan_target, start}, std::pair{sheared, start},
                                   std::pair{endpoint_pose(arm, start), nan_start}}) {
    const IkResult r = solve_ik(arm, target, q0);
    EXPECT_EQ(r.status, IkStatus::invalid_input);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_TRUE(within_limits(arm, r.q));
  }
}

TEST(RobotIk, BenchReportsRateAndTime) {
  const RobotModel m = baxter_model();
  const IkBenchStats a = bench_ik(m.arm(Side::left), 40, 7);
  const IkBenchStats b = bench_ik(m.arm(Side::left), 40, 7);
  EXPECT_EQ(a.poses, 40);
  EXPECT_EQ(a.solved, b.solved);  // same targets, same restarts
  EXPECT_DOUBLE_EQ(a.mean_iterations, b.mean_iterations);
  EXPECT_GE(a.success_rate, 0.95);
  EXPECT_EQ(a.outside_limits, 0);
  EXPECT_GT(a.median_us, 0.0);
  EXPECT_LE(a.median_us, a.p95_us);
  EXPECT_LE(a.p95_us, a.max_us);
  EXPECT_LT(a.max_position_error_m, IkOptions{}.position_tolerance * 1.0001);
  EXPECT_EQ(bench_ik(m.arm(Side::left), 0, 7).poses, 0);
}

}  // namespace
}  // namespace slamm::robot
