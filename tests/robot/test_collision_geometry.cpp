// Exact convex distances (robot/planning/distance.h) against closed forms and dense sampling
// on fresh random placements, and the arm's collision checker: the neutral pose is free, the
// table and the other arm are hit where they should be, and the bound on how far the arm's
// points travel between two configurations holds (motion checks rest on it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/ik.h"
#include "robot/kinematics/sampling.h"
#include "robot/planning/collision_checker.h"
#include "robot/planning/distance.h"
#include "robot/planning/planning_scene.h"
#include "robot/planning/robot_collision_model.h"
#include "robot/sim/scene_parser.h"
#include "robot/sim/shape_geometry.h"

namespace slamm::planning {
namespace {

std::uint32_t seed_for_test() {
  const std::uint32_t s = std::random_device{}();
  ::testing::Test::RecordProperty("seed", std::to_string(s));
  std::printf("[ seed     ] %u\n", s);
  return s;
}

Eigen::Isometry3d random_pose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  std::normal_distribution<double> g(0, 1);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  T.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return T;
}

Eigen::Vector3d random_point(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return {u(rng), u(rng), u(rng)};
}

double point_box(const Eigen::Vector3d& p, const Eigen::Isometry3d& T,
                 const Eigen::Vector3d& size) {
  return ((T.inverse() * p).cwiseAbs() - size / 2).cwiseMax(0.0).norm();
}

double point_cylinder(const Eigen::Vector3d& p, const Eigen::Isometry3d& T, double r, double h) {
  const Eigen::Vector3d q = T.inverse() * p;
  return std::hypot(std::max(0.0, std::hypot(q.x(), q.y()) - r),
                    std::max(0.0, std::abs(q.z()) - h / 2));
}

TEST(ConvexDistance, SegmentSegmentMatchesDenseSampling) {
  std::mt19937 rng(seed_for_test());
  for (int trial = 0; trial < 80; ++trial) {
    const Eigen::Vector3d p0 = random_point(rng, 0.1), p1 = random_point(rng, 0.1);
    const Eigen::Vector3d q0 = random_point(rng, 0.1) + Eigen::Vector3d(0.05, 0, 0);
    const Eigen::Vector3d q1 = trial % 10 == 0 ? Eigen::Vector3d(q0 + (p1 - p0))  // parallel
                                               : random_point(rng, 0.1);
    const double exact = segment_segment_distance(p0, p1, q0, q1);
    double sampled = std::numeric_limits<double>::infinity();
    constexpr int n = 120;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j)
        sampled = std::min(sampled, ((p0 + (p1 - p0) * i / n) - (q0 + (q1 - q0) * j / n)).norm());
    // The grid's points lie within half a grid step of the true closest points.
    const double slack = ((p1 - p0).norm() + (q1 - q0).norm()) / n;
    EXPECT_LE(exact, sampled + 1e-12) << trial;
    EXPECT_GE(exact, sampled - slack) << trial;
    // GJK on the same cores agrees with the closed form.
    EXPECT_NEAR(gjk_core_distance(make_capsule(p0, p1, 0), make_capsule(q0, q1, 0)), exact, 1e-6)
        << trial;
  }
}

TEST(ConvexDistance, RoundShapesAgainstBoxesAndCylindersMatchClosedForms) {
  std::mt19937 rng(seed_for_test());
  std::uniform_real_distribution<double> size(0.01, 0.1);
  int apart = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Isometry3d T = random_pose(rng, 0.05);
    const Eigen::Vector3d p = random_point(rng, 0.15);
    const double r = size(rng) / 4;
    double expected = 0, got = 0;
    if (trial % 2 == 0) {
      const Eigen::Vector3d e(size(rng), size(rng), size(rng));
      expected = point_box(p, T, e) - r;
      got = distance(make_sphere(p, r), make_box(T, e));
      // The same through GJK rather than the point-box closed form.
      if (point_box(p, T, e) > 0) {
        EXPECT_NEAR(gjk_core_distance(make_sphere(p, 0), make_box(T, e)), point_box(p, T, e), 1e-6);
      }
    } else {
      const double cr = size(rng), ch = size(rng);
      expected = point_cylinder(p, T, cr, ch) - r;
      got = distance(make_sphere(p, r), make_cylinder(T, cr, ch));
    }
    if (expected <= 0) {
      EXPECT_LE(got, 1e-6) << trial;  // overlap: any non-positive value
    } else {
      ++apart;
      EXPECT_NEAR(got, expected, 1e-6) << trial;
    }
  }
  EXPECT_GT(apart, 1000);
}

TEST(ConvexDistance, CapsuleToBoxMatchesSamplingAlongTheSegment) {
  std::mt19937 rng(seed_for_test());
  std::uniform_real_distribution<double> size(0.01, 0.1);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::Isometry3d T = random_pose(rng, 0.05);
    const Eigen::Vector3d e(size(rng), size(rng), size(rng));
    const Eigen::Vector3d a = random_point(rng, 0.15), b = random_point(rng, 0.15);
    double sampled = std::numeric_limits<double>::infinity();
    constexpr int n = 1000;
    for (int i = 0; i <= n; ++i) sampled = std::min(sampled, point_box(a + (b - a) * i / n, T, e));
    const double r = 0.01;
    const double got = distance(make_capsule(a, b, r), make_box(T, e));
    if (sampled - r <= 0) {
      EXPECT_LE(got, (b - a).norm() / n) << trial;
    } else {
      EXPECT_LE(got, sampled - r + 1e-9) << trial;
      EXPECT_GE(got, sampled - r - (b - a).norm() / n) << trial;
    }
  }
}

TEST(ConvexDistance, BoxesAndCylindersMatchExactGapsAndTheSimOverlapTest) {
  std::mt19937 rng(seed_for_test());
  std::uniform_real_distribution<double> size(0.01, 0.1), offset(-0.12, 0.12);
  // Boxes sharing one orientation: the gap is the norm of the per-axis interval gaps.
  for (int trial = 0; trial < 1000; ++trial) {
    const Eigen::Isometry3d R = random_pose(rng, 0);
    const Eigen::Vector3d ea(size(rng), size(rng), size(rng)), eb(size(rng), size(rng), size(rng));
    const Eigen::Vector3d offset_local(offset(rng), offset(rng), offset(rng));
    Eigen::Isometry3d Tb = R;
    Tb.translation() = R.linear() * offset_local;
    const Eigen::Vector3d gaps = (offset_local.cwiseAbs() - (ea + eb) / 2).cwiseMax(0.0);
    const double got = distance(make_box(R, ea), make_box(Tb, eb));
    if (gaps.norm() > 0) {
      EXPECT_NEAR(got, gaps.norm(), 1e-7) << trial;
    } else {
      EXPECT_LE(got, 0) << trial;
    }
  }
  // Any orientations: agrees with robot/sim's boolean GJK wherever the answer is clear (a
  // gap over 1 mm, or an overlap that survives shrinking both shapes by 1 mm).
  int apart = 0, overlapping = 0;
  for (int trial = 0; trial < 1500; ++trial) {
    const Eigen::Isometry3d Ta = random_pose(rng, 0.06), Tb = random_pose(rng, 0.06);
    sim::Shape a, b;
    Convex ca, cb;
    if (trial % 2) {
      a = {sim::ShapeKind::kBox, {size(rng), size(rng), size(rng)}, 0, 0};
      ca = make_box(Ta, a.extents);
    } else {
      a = {sim::ShapeKind::kCylinder, Eigen::Vector3d::Zero(), size(rng) / 2, size(rng)};
      ca = make_cylinder(Ta, a.radius, a.length);
    }
    b = {sim::ShapeKind::kCylinder, Eigen::Vector3d::Zero(), size(rng) / 2, size(rng)};
    cb = make_cylinder(Tb, b.radius, b.length);
    const double d = distance(ca, cb);
    if (d > 1e-3) {
      ++apart;
      EXPECT_FALSE(sim::shapes_intersect(a, Ta, b, Tb, 1e-4)) << trial << " d " << d;
      // The distance is a lower bound on the gap between any two points of the shapes
      // (GJK stops within 1e-7 of it).
      const Eigen::Vector3d dir = (Tb.translation() - Ta.translation()).normalized();
      EXPECT_LE(d, (support(cb, -dir) - support(ca, dir)).norm() + 1e-6) << trial;
    } else if (sim::shapes_intersect(a, Ta, b, Tb, 2e-3)) {
      ++overlapping;
      EXPECT_LE(d, 0) << trial;
    }
  }
  EXPECT_GT(apart, 300);
  EXPECT_GT(overlapping, 100);
  // A cylinder standing on a box's top face, lifted by a known gap.
  Eigen::Isometry3d up = Eigen::Isometry3d::Identity();
  up.translation().z() = 0.05 + 0.1 + 0.0123;
  EXPECT_NEAR(distance(make_box(Eigen::Isometry3d::Identity(), {0.3, 0.3, 0.1}),
                       make_cylinder(up, 0.04, 0.2)),
              0.0123, 1e-7);
}

class Checker : public ::testing::Test {
 protected:
  robot::RobotModel model = robot::baxter_model();
  RobotCollisionModel robot{model};
  sim::Scene scene = sim::default_scene();
  PlanningScene planning = planning_scene_from(scene);
  robot::RobotState neutral = [] {
    robot::RobotState s;
    s.left = s.right = robot::baxter_neutral_configuration();
    return s;
  }();
};

TEST_F(Checker, NeutralPoseIsFreeAndTheAllowedPairsAreListed) {
  for (robot::Side side : robot::kSides) {
    const CollisionChecker c(robot, planning, nullptr, side, neutral, StageRules{});
    const Contact worst = c.worst_pair(robot::baxter_neutral_configuration());
    std::printf(
        "[ measure  ] %s arm at neutral: smallest gap %.1f mm beyond the margin (%s - %s)\n",
        robot::to_string(side), 1e3 * worst.distance, worst.a.c_str(), worst.b.c_str());
    EXPECT_TRUE(c.valid(robot::baxter_neutral_configuration()));
  }
  std::printf("[ measure  ] %zu link geometries, self pairs dropped as touching at neutral:",
              robot.links().size());
  for (const auto& [a, b] : robot.touching_at_neutral())
    std::printf(" %s-%s", a.c_str(), b.c_str());
  std::printf("\n");
  // Links of different arms are never dropped.
  for (const auto& [a, b] : robot.touching_at_neutral()) {
    const auto side = [](const std::string& n) { return n.substr(0, n.find('_')); };
    const bool two_arms =
        (side(a) == "left" && side(b) == "right") || (side(a) == "right" && side(b) == "left");
    EXPECT_FALSE(two_arms) << a << " " << b;
  }
}

TEST_F(Checker, TableAndOtherArmAreHit) {
  const robot::ArmModel& left = model.arm(robot::Side::left);
  const robot::ArmModel& right = model.arm(robot::Side::right);
  // Tool pointing down 2 cm below the table top, clear of every object.
  const double table_z = planning.table.T_base_top.translation().z();
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
  down.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Eigen::Isometry3d into_table = down;
  into_table.translation() = Eigen::Vector3d(0.8, 0.5, table_z - 0.02);
  const robot::IkResult r =
      robot::solve_ik(left, into_table, robot::baxter_neutral_configuration());
  ASSERT_TRUE(r.solved());
  const CollisionChecker c(robot, planning, nullptr, robot::Side::left, neutral, StageRules{});
  const auto contact = c.first_contact(r.q);
  ASSERT_TRUE(contact);
  EXPECT_EQ(contact->b, "table");
  EXPECT_FALSE(c.motion_valid(robot::baxter_neutral_configuration(), r.q));
  // Both grippers at one point above the table between the arms: the arms meet.
  Eigen::Isometry3d middle = down;
  middle.translation() = Eigen::Vector3d(0.65, 0.0, table_z + 0.25);
  const robot::IkResult l = robot::solve_ik(left, middle, neutral.left);
  const robot::IkResult rr = robot::solve_ik(right, middle, neutral.right);
  ASSERT_TRUE(l.solved() && rr.solved());
  robot::RobotState other = neutral;
  other.right = rr.q;
  const CollisionChecker meet(robot, planning, nullptr, robot::Side::left, other, StageRules{});
  const auto self = meet.first_contact(l.q);
  ASSERT_TRUE(self);
  EXPECT_EQ(self->a.substr(0, 5), "left_");
  EXPECT_EQ(self->b.substr(0, 6), "right_");
  EXPECT_TRUE(c.valid(l.q));  // with the right arm back at neutral, the same pose is free
}

// Every point of the arm's shapes moves no farther than point_travel_bound() between two
// configurations (sampled along the straight joint-space line).
TEST_F(Checker, PointTravelBoundHolds) {
  std::mt19937 rng(seed_for_test());
  const CollisionChecker c(robot, planning, nullptr, robot::Side::right, neutral, StageRules{});
  const robot::ArmModel& arm = model.arm(robot::Side::right);
  double worst_ratio = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const JointVector a = robot::random_configuration(arm, rng);
    std::uniform_real_distribution<double> small(-0.2, 0.2);
    JointVector b = a;
    for (int j = 0; j < robot::kArmDof; ++j) b[j] += small(rng);
    b = robot::clamp_to_limits(arm, b);
    robot::RobotState sa = neutral, sb = neutral;
    sa.right = a;
    const auto pa = robot::link_poses(model, sa);
    double moved = 0;
    for (int k = 1; k <= 10; ++k) {
      sb.right = a + (b - a) * (k / 10.0);
      const auto pb = robot::link_poses(model, sb);
      for (const LinkGeometry& g : robot.links()) {
        if (g.arm != robot::Side::right) continue;
        // The extreme points of each shape along the axes, plus its centre.
        for (const Convex& s : g.shapes)
          for (int axis = 0; axis < 6; ++axis) {
            const Eigen::Vector3d dir = (axis % 2 ? -1.0 : 1.0) * Eigen::Vector3d::Unit(axis / 2);
            const Eigen::Vector3d local = s.pose * (s.half.cwiseProduct(dir)) + s.radius * dir;
            moved = std::max(moved, (pb[g.link] * local - pa[g.link] * local).norm());
          }
      }
    }
    const double bound = c.point_travel_bound(a, b);
    EXPECT_LE(moved, bound + 1e-12) << trial;
    worst_ratio = std::max(worst_ratio, moved / bound);
  }
  std::printf("[ measure  ] largest travel / bound: %.2f\n", worst_ratio);
}

}  // namespace
}  // namespace slamm::planning
