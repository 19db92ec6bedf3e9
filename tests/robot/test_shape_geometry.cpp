// The primitives' geometry that scene validation rests on: the GJK overlap test against
// closed-form answers on fresh random placements, volumes and support points.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "robot/sim/shape_geometry.h"
#include "robot/sim/shape_sdf.h"
#include "tests/support/random.h"

namespace slamm::sim {
namespace {

Shape box(double x, double y, double z) { return {ShapeKind::kBox, {x, y, z}, 0, 0}; }
Shape cylinder(double r, double h) { return {ShapeKind::kCylinder, {}, r, h}; }
Shape sphere(double r) { return {ShapeKind::kSphere, {}, r, 0}; }
Shape capsule(double r, double l) { return {ShapeKind::kCapsule, {}, r, l}; }

// Distance from a point to a placed shape (0 inside), in closed form.
double distance_to(const Shape& s, const Pose& T, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d q = T.inverse() * p_world;
  switch (s.kind) {
    case ShapeKind::kBox:
      return (q.cwiseAbs() - s.extents / 2).cwiseMax(0.0).norm();
    case ShapeKind::kSphere:
      return std::max(0.0, q.norm() - s.radius);
    case ShapeKind::kCylinder: {
      const double radial = std::max(0.0, std::hypot(q.x(), q.y()) - s.radius);
      const double axial = std::max(0.0, std::abs(q.z()) - s.length / 2);
      return std::hypot(radial, axial);
    }
    case ShapeKind::kCapsule: {
      const double half = s.length / 2 - s.radius;
      const Eigen::Vector3d on_axis(0, 0, std::clamp(q.z(), -half, half));
      return std::max(0.0, (q - on_axis).norm() - s.radius);
    }
  }
  return 0;
}

Pose random_pose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  std::normal_distribution<double> g(0, 1);
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return T;
}

// A sphere overlaps a shape exactly when its centre is nearer than its radius: GJK must agree
// wherever the answer is clear by more than the overlap tolerance.
TEST(ShapeGeometry, OverlapOfASphereWithEachPrimitiveMatchesClosedForm) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<double> size(0.01, 0.1);
  const double tolerance = 1e-4;
  int overlapping = 0, apart = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const double r = size(rng);
    Shape shape;
    switch (trial % 4) {
      case 0:
        shape = box(size(rng), size(rng), size(rng));
        break;
      case 1:
        shape = cylinder(size(rng), size(rng));
        break;
      case 2:
        shape = sphere(size(rng));
        break;
      default:
        shape = capsule(r, 2 * r + size(rng));
        break;
    }
    const Pose T_shape = random_pose(rng, 0.05);
    const Pose T_ball = random_pose(rng, 0.12);
    const double ball = size(rng);
    const double gap = distance_to(shape, T_shape, T_ball.translation()) - ball;
    if (std::abs(gap) < 2 * tolerance) continue;  // too close to call at the tolerance
    const bool expected = gap < 0;
    (expected ? overlapping : apart)++;
    EXPECT_EQ(shapes_intersect(shape, T_shape, sphere(ball), T_ball, tolerance), expected)
        << "trial " << trial << " gap " << gap;
    EXPECT_EQ(shapes_intersect(sphere(ball), T_ball, shape, T_shape, tolerance), expected);
  }
  EXPECT_GT(overlapping, 250);
  EXPECT_GT(apart, 250);
}

// Axis-aligned boxes overlap exactly when their intervals overlap on all three axes.
TEST(ShapeGeometry, OverlapOfAlignedBoxesMatchesIntervals) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<double> size(0.01, 0.1), offset(-0.1, 0.1);
  for (int trial = 0; trial < 2000; ++trial) {
    const Shape a = box(size(rng), size(rng), size(rng));
    const Shape b = box(size(rng), size(rng), size(rng));
    Pose Tb = Pose::Identity();
    Tb.translation() = Eigen::Vector3d(offset(rng), offset(rng), offset(rng));
    const Eigen::Vector3d slack =
        (a.extents + b.extents) / 2 - Tb.translation().cwiseAbs();  // > 0 on overlapping axes
    if (slack.cwiseAbs().minCoeff() < 2e-4) continue;
    EXPECT_EQ(shapes_intersect(a, Pose::Identity(), b, Tb), (slack.array() > 0).all()) << trial;
  }
}

TEST(ShapeGeometry, VolumesAndSupportPoints) {
  const double pi = std::numbers::pi;
  EXPECT_DOUBLE_EQ(volume(box(0.1, 0.2, 0.3)), 0.1 * 0.2 * 0.3);
  EXPECT_DOUBLE_EQ(volume(cylinder(0.1, 0.2)), pi * 0.01 * 0.2);
  EXPECT_DOUBLE_EQ(volume(capsule(0.1, 0.5)), pi * 0.01 * 0.3 + 4.0 / 3 * pi * 0.001);
  // A cylinder lying on its side (axis along x) reaches its radius down, not half its length.
  Pose lying = Pose::Identity();
  lying.linear() = Eigen::AngleAxisd(pi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_NEAR(support_point(cylinder(0.03, 0.2), lying, -Eigen::Vector3d::UnitZ()).z(), -0.03,
              1e-12);
  EXPECT_NEAR(support_point(capsule(0.02, 0.1), Pose::Identity(), Eigen::Vector3d::UnitZ()).z(),
              0.05, 1e-12);
}

// Outside a shape its signed distance is the closed-form distance; inside it is negative, and
// |d| is the radius of the largest ball about the point that stays inside (sampled directions).
TEST(ShapeGeometry, SignedDistanceOfEachPrimitive) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<double> size(0.01, 0.1), u(-0.08, 0.08);
  std::normal_distribution<double> g(0, 1);
  int inside = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::array<Shape, 4> shapes{box(size(rng), size(rng), size(rng)), cylinder(size(rng), size(rng)),
                                      sphere(size(rng)), capsule(size(rng) / 2, 0.12)};
    const Shape& s = shapes[static_cast<std::size_t>(trial % 4)];
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const double d = signed_distance(s, p);
    const double outside = distance_to(s, Pose::Identity(), p);
    if (outside > 0) {
      EXPECT_NEAR(d, outside, 1e-12) << trial;
      continue;
    }
    ++inside;
    ASSERT_LT(d, 0) << trial;
    bool pokes_out = false;
    for (int k = 0; k < 2000; ++k) {
      const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      EXPECT_EQ(distance_to(s, Pose::Identity(), p - 0.99 * d * dir), 0.0) << trial;
      pokes_out |= distance_to(s, Pose::Identity(), p - 1.05 * d * dir) > 0;
    }
    EXPECT_TRUE(pokes_out) << trial;
  }
  EXPECT_GT(inside, 20);
  // An object is the union of its parts: a point inside either part is inside the object.
  SceneObject o;
  o.parts = {Part{box(0.1, 0.1, 0.1), Pose::Identity(), {}}, Part{sphere(0.05), Pose::Identity(), {}}};
  o.parts[1].T_object_part.translation() = Eigen::Vector3d(0.1, 0, 0);
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(1, 2, 3);
  EXPECT_NEAR(signed_distance(o, T, Eigen::Vector3d(1.14, 2, 3)), -0.01, 1e-12);
  EXPECT_NEAR(signed_distance(o, T, Eigen::Vector3d(1, 2, 3.07)), 0.02, 1e-12);
}

TEST(ShapeGeometry, TableBoxesStandOnTheFloorUnderTheTop) {
  Table t;
  t.size = {0.8, 1.2};
  t.height = 0.78;
  t.thickness = 0.03;
  t.T_world_table.translation() = Eigen::Vector3d(0.9, 0, 0.78);
  const auto boxes = table_boxes(t);
  ASSERT_EQ(boxes.size(), 5u);
  EXPECT_NEAR(boxes[0].T_world_box.translation().z() + boxes[0].extents.z() / 2, 0.78, 1e-12);
  for (std::size_t i = 1; i < boxes.size(); ++i) {
    EXPECT_NEAR(boxes[i].T_world_box.translation().z() - boxes[i].extents.z() / 2, 0, 1e-12);
    EXPECT_NEAR(boxes[i].T_world_box.translation().z() + boxes[i].extents.z() / 2, 0.75, 1e-12);
  }
}

}  // namespace
}  // namespace slamm::sim
