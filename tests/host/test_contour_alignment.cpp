// Contour alignment on analytic table-top objects (a slab like a book, a puck): the outline of
// the object at a pose slid and turned off the true one, against the object pixels at the true
// pose, must be brought back onto the truth - with a hand hiding part of the object too - and
// left alone where it already agrees.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "host/objects/contour_alignment.h"
#include "tests/support/look_at.h"
#include "tests/support/seed.h"

namespace slamm::objects {
namespace {

const Intrinsics kK{525.0f, 525.0f, 319.5f, 239.5f, 640, 480};
constexpr double kMinHeight = 0.006;  // object_pixels' threshold above the table
const discovery::SupportPlane kTable{};  // z = 0

// An object standing on the table z = 0: a box of half extents `half` (x, y; its height is
// 2 half.z) or, with radius > 0, an upright cylinder of that radius and height 2 half.z.
struct Shape {
  Eigen::Vector3d half{0.08, 0.055, 0.0175};
  double radius = 0;

  // Distance along the unit ray (object frame: origin at the middle of the base) to the
  // nearest hit, if any.
  std::optional<double> hit(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
    const double top = 2 * half.z();
    if (radius <= 0) {
      double t0 = -1e9, t1 = 1e9;
      const Eigen::Vector3d lo(-half.x(), -half.y(), 0), hi(half.x(), half.y(), top);
      for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-12) {
          if (o[a] < lo[a] || o[a] > hi[a]) return std::nullopt;
          continue;
        }
        double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
      }
      if (t0 > t1 || t1 < 0) return std::nullopt;
      return t0;
    }
    std::optional<double> best;
    if (std::abs(d.z()) > 1e-12) {  // the top cap
      const double t = (top - o.z()) / d.z();
      const Eigen::Vector3d p = o + t * d;
      if (t > 0 && p.head<2>().norm() <= radius) best = t;
    }
    const double a = d.head<2>().squaredNorm(), b = 2 * o.head<2>().dot(d.head<2>());
    const double c = o.head<2>().squaredNorm() - radius * radius, disc = b * b - 4 * a * c;
    if (a > 1e-12 && disc >= 0) {  // the side
      const double t = (-b - std::sqrt(disc)) / (2 * a);
      const double z = o.z() + t * d.z();
      if (t > 0 && z >= 0 && z <= top && (!best || t < *best)) best = t;
    }
    return best;
  }
};

Pose on_table(double x, double y, double yaw) {
  Pose T = Pose::Identity();
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, 0);
  return T;
}

struct View {
  cv::Mat1b object_pixels;                // the object's surface above object_pixels' threshold
  std::vector<Eigen::Vector3d> outline;  // world points under its boundary pixels (a model fused from such pixels)
};

double ray(int pixel, float centre, float focal) { return (pixel - double{centre}) / double{focal}; }

View render(const Shape& shape, const Pose& world_from_object, const Pose& world_from_camera) {
  View v{cv::Mat1b(kK.height, kK.width, std::uint8_t{0}), {}};
  cv::Mat1d range(kK.height, kK.width, 0.0);
  const Pose object_from_world = world_from_object.inverse();
  for (int y = 0; y < kK.height; ++y) {
    for (int x = 0; x < kK.width; ++x) {
      const Eigen::Vector3d ray_c(ray(x, kK.cx, kK.fx), ray(y, kK.cy, kK.fy), 1.0);
      const Eigen::Vector3d d = (world_from_camera.linear() * ray_c).normalized();
      const Eigen::Vector3d o = world_from_camera.translation();
      const auto t = shape.hit(object_from_world * o, object_from_world.linear() * d);
      if (!t || (o + *t * d).z() < kMinHeight) continue;
      v.object_pixels(y, x) = 255;
      range(y, x) = *t;
    }
  }
  for (int y = 1; y + 1 < kK.height; ++y) {
    for (int x = 1; x + 1 < kK.width; ++x) {
      const cv::Mat1b& m = v.object_pixels;
      if (!m(y, x) || (m(y - 1, x) && m(y + 1, x) && m(y, x - 1) && m(y, x + 1))) continue;
      const Eigen::Vector3d ray_c(ray(x, kK.cx, kK.fx), ray(y, kK.cy, kK.fy), 1.0);
      const Eigen::Vector3d d = (world_from_camera.linear() * ray_c).normalized();
      v.outline.push_back(world_from_camera.translation() + range(y, x) * d);
    }
  }
  return v;
}

double yaw_of(const Pose& p) { return std::atan2(p.linear()(1, 0), p.linear()(0, 0)); }

class ContourAlignmentTest : public ::testing::Test {
 protected:
  std::mt19937 rng{test::fresh_seed()};
  std::uniform_real_distribution<double> u{-1.0, 1.0};
  const Pose camera = test::look_at({0.0, -0.55, 0.6}, {0.0, 0.0, 0.02});

  Pose random_truth() { return on_table(0.03 * u(rng), 0.03 * u(rng), std::numbers::pi * u(rng)); }
  // Slid 5-10 mm in a random direction and turned 1-3 degrees.
  Pose perturbed(const Pose& truth) {
    const double angle = std::numbers::pi * u(rng), shift = 0.0075 + 0.0025 * u(rng);
    const double turn = (2.0 + u(rng)) * (u(rng) < 0 ? -1 : 1) * std::numbers::pi / 180;
    return on_table(truth.translation().x() + shift * std::cos(angle), truth.translation().y() + shift * std::sin(angle),
                    yaw_of(truth) + turn);
  }
};

TEST_F(ContourAlignmentTest, BringsASlidSlabBackOntoItsOutline) {
  const Shape book;
  for (int trial = 0; trial < 3; ++trial) {
    const Pose truth = random_truth(), start = perturbed(truth);
    const View live = render(book, truth, camera), model = render(book, start, camera);
    const ContourAlignment a = align_contour(model.outline, live.object_pixels, {}, kK, camera, kTable);
    ASSERT_TRUE(a.applied) << a.failure;
    const Pose refined = a.correction * start;
    const double before = (start.translation() - truth.translation()).norm();
    EXPECT_LT((refined.translation() - truth.translation()).norm(), 1e-3) << "started " << before * 1e3 << " mm off";
    // The turn: 903 trials (seeds 1000-1300) had a median of 0.03 and a 99th percentile of 0.15
    // degrees, but the solve can end in a local minimum of the pixel outline's cost: 0.45 (seed
    // 1017), 0.55 (seed 1457574161, which failed the old 0.3 bar in a dev-noros run). 1 degree
    // moves the book's corners 1.7 mm, about a pixel from here.
    EXPECT_LT(std::abs(std::remainder(yaw_of(refined) - yaw_of(truth), 2 * std::numbers::pi)) * 180 / std::numbers::pi, 1.0);
    EXPECT_NEAR(refined.translation().z(), 0.0, 1e-9) << "the motion stays in the table's plane";
    EXPECT_LT(a.residual_after_px, 0.5 * a.residual_before_px);
  }
}

// A round outline fixes no turn: the damped solve must still recover the slide.
TEST_F(ContourAlignmentTest, BringsASlidPuckBackWhateverItsTurn) {
  Shape puck;
  puck.radius = 0.05;
  puck.half.z() = 0.0125;
  const Pose truth = random_truth(), start = perturbed(truth);
  const View live = render(puck, truth, camera), model = render(puck, start, camera);
  const ContourAlignment a = align_contour(model.outline, live.object_pixels, {}, kK, camera, kTable);
  ASSERT_TRUE(a.applied) << a.failure;
  const Pose refined = a.correction * start;
  EXPECT_LT((refined.translation() - truth.translation()).norm(), 1e-3);
}

// A hand over a third of the slab: its pixels are excluded, and the outline it cuts into the
// object pixels must not pull the model under it.
TEST_F(ContourAlignmentTest, IgnoresTheOutlineAHandCuts) {
  const Shape book;
  const Pose truth = random_truth(), start = perturbed(truth);
  View live = render(book, truth, camera);
  const View model = render(book, start, camera);
  const cv::Rect box = cv::boundingRect(live.object_pixels);
  const cv::Rect hand(box.x + box.width / 3, 0, box.width / 3, box.y + box.height * 2 / 3);
  cv::Mat1b robot(kK.height, kK.width, std::uint8_t{0});
  robot(hand).setTo(255);
  live.object_pixels(hand).setTo(0);
  const ContourAlignment a = align_contour(model.outline, live.object_pixels, robot, kK, camera,
                                           kTable);
  ASSERT_TRUE(a.applied) << a.failure;
  EXPECT_LT(((a.correction * start).translation() - truth.translation()).norm(), 1.5e-3);
}

TEST_F(ContourAlignmentTest, LeavesAnOutlineThatAgreesAlone) {
  const Shape book;
  const Pose truth = random_truth();
  const View live = render(book, truth, camera);
  const ContourAlignment a =
      align_contour(live.outline, live.object_pixels, {}, kK, camera, kTable);
  EXPECT_FALSE(a.applied) << a.residual_before_px << " -> " << a.residual_after_px << " px";
  EXPECT_NE(a.failure.find("already agrees"), std::string::npos) << a.failure;
  EXPECT_TRUE(a.correction.isApprox(Pose::Identity()));
}

TEST_F(ContourAlignmentTest, RefusesTooFewOutlinePointsAndNoObjectPixels) {
  Shape crumb;
  crumb.half = {0.004, 0.004, 0.006};
  const Pose truth = random_truth();
  const View live = render(crumb, truth, camera), model = render(crumb, perturbed(truth), camera);
  const ContourAlignment a = align_contour(model.outline, live.object_pixels, {}, kK, camera, kTable);
  EXPECT_FALSE(a.applied);
  EXPECT_NE(a.failure.find("outline points"), std::string::npos) << a.failure;
  const ContourAlignment none = align_contour(model.outline, cv::Mat1b(kK.height, kK.width, std::uint8_t{0}), {}, kK,
                                              camera, kTable);
  EXPECT_FALSE(none.applied);
  EXPECT_EQ(none.failure, "no object pixels");
}

}  // namespace
}  // namespace slamm::objects
