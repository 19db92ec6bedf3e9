// SE(3) helpers: the exponential map against Rodrigues' formula and finite composition, the
// rigidity check on the kinds of broken matrices data sets contain.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

#include "host/core/pose.h"
#include "tests/support/random.h"

namespace slamm {
namespace {

TEST(Pose, ExpMapGivesARotationOfTheTwistsAngleAboutItsAxis) {
  std::mt19937 rng(test::fresh_seed());
  std::normal_distribution<double> g(0.0, 1.0);
  for (int i = 0; i < 50; ++i) {
    const Eigen::Vector3d axis = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const double angle = std::abs(g(rng));
    Vector6d twist;
    twist << g(rng), g(rng), g(rng), angle * axis;
    const Pose p = exp_se3(twist);
    EXPECT_TRUE(rigidity_problem(p.matrix(), 1e-9).empty());
    EXPECT_TRUE(p.linear().isApprox(Eigen::AngleAxisd(angle, axis).toRotationMatrix(), 1e-9));
    // rotation_angle is the canonical angle in [0, pi]; |N(0, 1)| exceeds pi in 0.2 % of draws.
    EXPECT_NEAR(rotation_angle(p), angle <= std::numbers::pi ? angle : 2 * std::numbers::pi - angle, 1e-9);
    // exp(t) = exp(t/2)^2: the translation follows the screw motion, not the twist's v.
    const Pose half = exp_se3(twist / 2);
    EXPECT_TRUE((half * half).matrix().isApprox(p.matrix(), 1e-9));
  }
  Vector6d small;
  small << 1e-3, 0, 0, 1e-12, 0, 0;  // the series branch
  EXPECT_NEAR(exp_se3(small).translation().x(), 1e-3, 1e-12);
}

TEST(Pose, RigidityProblemNamesWhatIsWrong) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  EXPECT_EQ(rigidity_problem(m), "");
  m(0, 3) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(rigidity_problem(m).find("non-finite"), std::string::npos);
  m = Eigen::Matrix4d::Identity();
  m(3, 0) = 0.5;
  EXPECT_NE(rigidity_problem(m).find("last row"), std::string::npos);
  m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() *= 1.01;  // a 1 % scale
  EXPECT_NE(rigidity_problem(m).find("orthonormal"), std::string::npos);
  m = Eigen::Matrix4d::Identity();
  m(2, 2) = -1;  // a mirror
  EXPECT_NE(rigidity_problem(m).find("reflection"), std::string::npos);
  // 7-Scenes-like rounding (1.6e-4) passes the default tolerance and orthonormalizes away.
  m = Eigen::Matrix4d::Identity();
  m(0, 1) = 1.6e-4;
  EXPECT_EQ(rigidity_problem(m), "");
  EXPECT_TRUE(rigidity_problem(orthonormalized(m).matrix(), 1e-12).empty());
}

TEST(Pose, ToGlmIsColumnMajor) {
  Pose p = Pose::Identity();
  p.translation() = Eigen::Vector3d(1, 2, 3);
  const glm::mat4 m = to_glm(p);
  EXPECT_FLOAT_EQ(m[3][0], 1.0f);
  EXPECT_FLOAT_EQ(m[3][2], 3.0f);
}

}  // namespace
}  // namespace slamm
