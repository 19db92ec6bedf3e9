// ATE and RPE against trajectories whose errors are known by construction: a rigidly moved copy
// (aligned ATE 0, unaligned ATE the offset, RPE 0), a constant error per step (RPE that error),
// and hand-computed small cases, with frames missing ground truth skipped.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <stdexcept>
#include <vector>

#include "host/core/pose.h"
#include "host/slam/trajectory_metrics.h"
#include "tests/support/random.h"

namespace slamm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A random smooth-ish camera path: each step a random twist of up to 5 cm and ~3 deg.
std::vector<Pose> random_trajectory(std::mt19937& rng, std::size_t n) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Pose> poses;
  Vector6d start;
  for (auto& v : start) v = 2 * u(rng);
  poses.push_back(exp_se3(start));
  while (poses.size() < n) {
    Vector6d step;
    for (int k = 0; k < 3; ++k) step[k] = 0.05 * u(rng);
    for (int k = 3; k < 6; ++k) step[k] = 0.05 * u(rng);
    poses.push_back(poses.back() * exp_se3(step));
  }
  return poses;
}

std::vector<std::optional<Pose>> all_present(const std::vector<Pose>& poses) {
  return {poses.begin(), poses.end()};
}

Pose rotation_about(const Eigen::Vector3d& axis, double degrees) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(degrees * kDeg, axis.normalized()).toRotationMatrix();
  return p;
}

TEST(TrajectoryMetrics, RigidlyMovedCopyHasZeroAlignedErrorAndTheOffsetUnaligned) {
  std::mt19937 rng(test::fresh_seed());
  const auto truth = random_trajectory(rng, 60);
  const Eigen::Vector3d offset(0.3, -0.4, 1.2);  // |offset| = 1.3

  // A pure shift in the world: every position off by exactly `offset`.
  Pose shift = Pose::Identity();
  shift.translation() = offset;
  std::vector<Pose> shifted;
  for (const Pose& g : truth) shifted.push_back(shift * g);
  const auto e = trajectory_errors(shifted, all_present(truth));
  EXPECT_EQ(e.pairs, 60u);
  EXPECT_EQ(e.relative_pairs, 59u);
  EXPECT_NEAR(e.ate_rmse_m, 1.3, 1e-12);
  EXPECT_NEAR(e.ate_rmse_aligned_m, 0, 1e-9);
  EXPECT_NEAR(e.rpe_trans_rmse_m, 0, 1e-9);
  EXPECT_NEAR(e.rpe_rot_rmse_deg, 0, 1e-6);

  // A general rigid motion (rotation too): alignment removes it entirely; unaligned, the error
  // is the RMS of |T g - g|, computed here directly.
  Pose motion = rotation_about({0.2, 1, -0.5}, 33);
  motion.translation() = offset;
  std::vector<Pose> moved;
  double sum = 0;
  for (const Pose& g : truth) {
    moved.push_back(motion * g);
    sum += (motion * g.translation() - g.translation()).squaredNorm();
  }
  const auto m = trajectory_errors(moved, all_present(truth));
  EXPECT_NEAR(m.ate_rmse_m, std::sqrt(sum / 60), 1e-12);
  EXPECT_GT(m.ate_rmse_m, 0.5);
  EXPECT_NEAR(m.ate_rmse_aligned_m, 0, 1e-9);
  // Relative motions do not see a change of world frame.
  EXPECT_NEAR(m.rpe_trans_rmse_m, 0, 1e-9);
  EXPECT_NEAR(m.rpe_rot_rmse_deg, 0, 1e-6);
}

TEST(TrajectoryMetrics, ConstantPerStepErrorIsTheRelativePoseError) {
  std::mt19937 rng(test::fresh_seed());
  const auto truth = random_trajectory(rng, 40);
  // Each estimated step is the true step followed by D: 2 cm and 0.5 deg off.
  Pose d = rotation_about({1, -2, 0.5}, 0.5);
  d.translation() = Eigen::Vector3d(0.012, -0.016, 0);  // 2 cm
  std::vector<Pose> estimate = {truth[0]};
  for (std::size_t i = 0; i + 1 < truth.size(); ++i) {
    estimate.push_back(estimate.back() * (truth[i].inverse() * truth[i + 1]) * d);
  }
  const auto e = trajectory_errors(estimate, all_present(truth));
  EXPECT_EQ(e.relative_pairs, 39u);
  EXPECT_NEAR(e.rpe_trans_rmse_m, 0.02, 1e-9);
  EXPECT_NEAR(e.rpe_rot_rmse_deg, 0.5, 1e-7);
  // The drift accumulates into the absolute error; a fit can only reduce it.
  EXPECT_GT(e.ate_rmse_m, 0.02);
  EXPECT_LE(e.ate_rmse_aligned_m, e.ate_rmse_m + 1e-12);
}

TEST(TrajectoryMetrics, HandComputedAbsoluteErrorAndMissingGroundTruth) {
  // Positions 0: (0,0,0) vs (0,0,0.1); 1: no ground truth; 2: (1,0,0) vs (1,0,0.3);
  // 3: (2,0,0) vs (2,0,0). ATE = sqrt((0.1^2 + 0.3^2 + 0) / 3).
  const auto at = [](double x, double z) {
    Pose p = Pose::Identity();
    p.translation() = Eigen::Vector3d(x, 0, z);
    return p;
  };
  const std::vector<Pose> estimate = {at(0, 0.1), at(5, 5), at(1, 0.3), at(2, 0)};
  const std::vector<std::optional<Pose>> truth = {at(0, 0), std::nullopt, at(1, 0), at(2, 0)};
  const auto e = trajectory_errors(estimate, truth);
  EXPECT_EQ(e.pairs, 3u);
  EXPECT_NEAR(e.ate_rmse_m, std::sqrt((0.01 + 0.09) / 3), 1e-12);
  // Only frames 2 -> 3 are consecutive with ground truth: estimated step (1, 0, -0.3), true
  // step (1, 0, 0), both without rotation, so E is a pure translation of 0.3.
  EXPECT_EQ(e.relative_pairs, 1u);
  EXPECT_NEAR(e.rpe_trans_rmse_m, 0.3, 1e-12);
  EXPECT_NEAR(e.rpe_rot_rmse_deg, 0, 1e-9);
  EXPECT_LE(e.ate_rmse_aligned_m, e.ate_rmse_m);
}

TEST(TrajectoryMetrics, RotationOnlyStepErrorInDegrees) {
  // Ground truth stands still; the estimate turns 2 deg about z per step.
  const std::vector<Pose> estimate = {Pose::Identity(), rotation_about({0, 0, 1}, 2), rotation_about({0, 0, 1}, 4)};
  const std::vector<std::optional<Pose>> truth(3, Pose::Identity());
  const auto e = trajectory_errors(estimate, truth);
  EXPECT_NEAR(e.rpe_rot_rmse_deg, 2, 1e-9);
  EXPECT_NEAR(e.rpe_trans_rmse_m, 0, 1e-12);
  EXPECT_NEAR(e.ate_rmse_m, 0, 1e-12);
}

TEST(TrajectoryMetrics, UndefinedMeasuresAreNaNAndLengthsMustMatch) {
  const std::vector<Pose> estimate(3, Pose::Identity());
  const std::vector<std::optional<Pose>> none(3);
  const auto e = trajectory_errors(estimate, none);
  EXPECT_EQ(e.pairs, 0u);
  EXPECT_TRUE(std::isnan(e.ate_rmse_m));
  EXPECT_TRUE(std::isnan(e.ate_rmse_aligned_m));
  EXPECT_TRUE(std::isnan(e.rpe_trans_rmse_m));
  EXPECT_TRUE(std::isnan(e.rpe_rot_rmse_deg));
  const std::vector<std::optional<Pose>> alternate = {Pose::Identity(), std::nullopt, Pose::Identity()};
  const auto a = trajectory_errors(estimate, alternate);
  EXPECT_EQ(a.pairs, 2u);
  EXPECT_DOUBLE_EQ(a.ate_rmse_m, 0);
  EXPECT_TRUE(std::isnan(a.rpe_trans_rmse_m)) << "no two consecutive frames have ground truth";
  EXPECT_THROW(trajectory_errors(estimate, std::vector<std::optional<Pose>>(2)), std::invalid_argument);
}

}  // namespace
}  // namespace slamm
