// The interpolation every backend and the safety layer share (robot/hardware/joint_trajectory.h):
// through each waypoint at its time, at rest at both ends, no overshoot between waypoints,
// velocity and acceleration the derivatives of position, and an exact peak velocity.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "robot/hardware/joint_trajectory.h"
#include "tests/support/seed.h"

namespace slamm::hardware {
namespace {

std::vector<ArmWaypoint> random_waypoints(std::mt19937& rng, int n, double first_time) {
  std::uniform_real_distribution<double> q(-1.5, 1.5), dt(0.05, 1.0);
  std::vector<ArmWaypoint> w;
  double t = first_time;
  for (int i = 0; i < n; ++i) {
    ArmWaypoint p;
    p.time = t;
    for (int j = 0; j < robot::kArmDof; ++j) p.q[j] = q(rng);
    // Now and then a joint holds still or repeats a value: pauses and reversals.
    if (i > 0 && q(rng) > 1.0) p.q[2] = w.back().q[2];
    w.push_back(p);
    t += dt(rng);
  }
  return w;
}

TEST(JointTrajectory, PassesThroughEveryWaypointAndRestsAtTheEnds) {
  std::mt19937 rng(test::fresh_seed());
  for (double first : {0.0, 0.4}) {
    const JointVector start = JointVector::Constant(0.1);
    const auto w = random_waypoints(rng, 12, first);
    const ArmSpline spline(w, start);
    for (const ArmWaypoint& p : w) EXPECT_LT((spline.at(p.time).q - p.q).norm(), 1e-12);
    EXPECT_TRUE(spline.at(-1.0).velocity.isZero());
    EXPECT_TRUE(spline.at(w.back().time + 1).velocity.isZero());
    // Continuous: 1 ns from the ends the joints are nearly at rest (the random segments
    // accelerate at up to ~1e4 rad/s^2).
    EXPECT_LT(spline.at(1e-9).velocity.norm(), 1e-4);
    EXPECT_LT(spline.at(w.back().time - 1e-9).velocity.norm(), 1e-4);
    EXPECT_EQ(spline.at(w.back().time + 1).q, w.back().q);
    // A waypoint at t = 0 is the start; otherwise the arm starts where it is.
    EXPECT_EQ(spline.at(0).q, first > 0 ? start : w.front().q);
    EXPECT_EQ(spline.segment_count(), first > 0 ? w.size() : w.size() - 1);
  }
}

TEST(JointTrajectory, StaysBetweenNeighbouringWaypointsWithConsistentDerivatives) {
  std::mt19937 rng(test::fresh_seed());
  const auto w = random_waypoints(rng, 20, 0.3);
  const ArmSpline spline(w, JointVector::Zero());
  const double h = 1e-6;
  double worst_overshoot = 0, worst_velocity = 0, worst_acceleration = 0, worst_peak = 0;
  for (std::size_t i = 0; i < spline.segment_count(); ++i) {
    const double t0 = spline.segment_start(i), t1 = spline.segment_end(i);
    const JointVector a = spline.at(t0).q, b = spline.at(t1).q;
    JointVector sampled_peak = JointVector::Zero();
    for (int k = 0; k <= 200; ++k) {
      const double t = t0 + (t1 - t0) * k / 200.0;
      const ArmSample s = spline.at(t);
      const JointVector over = (s.q - a.cwiseMax(b)).cwiseMax(a.cwiseMin(b) - s.q);
      worst_overshoot = std::max(worst_overshoot, over.maxCoeff());
      sampled_peak = sampled_peak.cwiseMax(s.velocity.cwiseAbs());
      // Derivatives inside the segment only: at the waypoints the acceleration jumps (C1).
      if (k == 0 || k == 200) continue;
      const ArmSample before = spline.at(t - h), after = spline.at(t + h);
      worst_velocity = std::max(
          worst_velocity, ((after.q - before.q) / (2 * h) - s.velocity).cwiseAbs().maxCoeff());
      worst_acceleration = std::max(
          worst_acceleration,
          ((after.velocity - before.velocity) / (2 * h) - s.acceleration).cwiseAbs().maxCoeff());
    }
    const JointVector peak = spline.peak_velocity(i);
    EXPECT_TRUE((peak.array() >= sampled_peak.array() - 1e-12).all()) << "segment " << i;
    worst_peak = std::max(
        worst_peak, (peak - sampled_peak).cwiseAbs().maxCoeff() / std::max(1.0, peak.maxCoeff()));
  }
  EXPECT_LT(worst_overshoot, 1e-12);
  EXPECT_LT(worst_velocity, 1e-5);
  EXPECT_LT(worst_acceleration, 1e-3);
  EXPECT_LT(worst_peak, 1e-4);  // 200 samples per segment find the peak to this
}

}  // namespace
}  // namespace slamm::hardware
