// fit_circle on fresh random arcs: the part of a cylinder's cross-section one view sees (120
// degrees and more) with a millimetre of noise gives back its centre and radius; an L of two
// box sides 4 cm or longer fits worse than 2 mm; too few or collinear points give nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "host/core/circle_fit.h"
#include "tests/support/seed.h"

namespace slamm {
namespace {

TEST(CircleFit, AnArcOfACylinderGivesBackItsCentreAndRadius) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, 0.0007);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector2d centre(u(rng) - 0.5, u(rng) - 0.5);
    const double radius = 0.015 + 0.05 * u(rng);
    const double arc = (120 + 210 * u(rng)) * std::numbers::pi / 180, start = 2 * std::numbers::pi * u(rng);
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < 200; ++i) {
      const double a = start + arc * (i + u(rng)) / 200;  // spread as a mesh's vertices are
      points.push_back(centre + (radius + noise(rng)) * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    const auto c = fit_circle(points);
    ASSERT_TRUE(c.has_value());
    EXPECT_LT((c->centre - centre).norm(), 0.0015) << "radius " << radius << ", arc " << arc * 180 / std::numbers::pi;
    EXPECT_NEAR(c->radius, radius, 0.0015);
    EXPECT_LT(c->rms, 0.001);
    EXPECT_NEAR(c->arc_deg, arc * 180 / std::numbers::pi, 10);
  }
}

TEST(CircleFit, TwoSidesOfABoxFitBadly) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const double a = 0.04 + 0.08 * u(rng), b = 0.04 + 0.08 * u(rng);  // the two sides, metres
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < 100; ++i) points.emplace_back(a * u(rng), 0.0);
    for (int i = 0; i < 100; ++i) points.emplace_back(0.0, b * u(rng));
    const auto c = fit_circle(points);
    if (!c) continue;
    // model_box's rule takes a section for round up to 2 mm (and then asks its normals).
    EXPECT_GT(c->rms, 0.002) << a << " x " << b;
  }
}

TEST(CircleFit, TooFewOrCollinearPointsGiveNothing) {
  EXPECT_FALSE(fit_circle({{0, 0}, {1, 1}}).has_value());
  EXPECT_FALSE(fit_circle({{0, 0}, {1, 1}, {2, 2}, {3, 3}}).has_value());
}

}  // namespace
}  // namespace slamm
