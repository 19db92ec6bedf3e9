// The pixels an object's learner leaves to the robot (host/objects/robot_exclusion.h): a
// finger's own pixels and what lies at its depth or behind it within the margin stay the
// robot's; what is clearly nearer than the finger - a held object in front of it - does not,
// nor does anything beyond the margin, wherever the finger is in the image (at its edges too).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>

#include "host/objects/robot_exclusion.h"
#include "tests/support/seed.h"

namespace slamm::objects {
namespace {

TEST(RobotExclusion, KeepsWhatIsInFrontOfTheRobotAndExcludesTheRestWithinTheMargin) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<double> u(0, 1);
  const RobotExclusionParams params;  // 6 px, 6 mm
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 80, h = 60;
    // A vertical finger 8-15 px wide at 0.6-1.2 m; the self-mask holds its depth in mm.
    // Anywhere across the image, its edges too (the work is confined to the robot's box).
    const int width = 8 + static_cast<int>(8 * u(rng)), x0 = static_cast<int>((w - width) * u(rng));
    const auto finger_mm = static_cast<std::uint32_t>(600 + 600 * u(rng));
    Image<std::uint32_t> robot(w, h, 0u);
    for (int y = 0; y < h; ++y) {
      for (int x = x0; x < x0 + width; ++x) robot.at(x, y) = finger_mm;
    }
    // Each pixel's reading: 0-30 mm nearer than the finger, or 0-30 mm behind it, or none.
    Image<std::uint16_t> depth(w, h, std::uint16_t{0});
    for (auto& d : depth.pixels) {
      const double r = u(rng);
      if (r < 0.1) continue;
      d = static_cast<std::uint16_t>(std::lround(finger_mm + (r < 0.55 ? -30 : 30) * u(rng)));
    }
    const Image<std::uint32_t> out = robot_exclusion(robot, depth, 0.001f, params);
    ASSERT_EQ(out.width, w);
    ASSERT_EQ(out.height, h);
    for (int y = params.margin_px; y < h - params.margin_px; ++y) {  // the ellipse's reach is exact along rows
      for (int x = 0; x < w; ++x) {
        const int off = x < x0 ? x0 - x : x >= x0 + width ? x - (x0 + width - 1) : 0;
        const bool near_finger = off <= params.margin_px;
        const double z = depth.at(x, y);
        const bool in_front = z != 0 && z < static_cast<double>(finger_mm) - 1000 * params.in_front_m;
        EXPECT_EQ(out.at(x, y) != 0, near_finger && !in_front)
            << "trial " << trial << " at (" << x << ", " << y << "): " << off << " px from the finger, depth " << z
            << " mm against its " << finger_mm;
      }
    }
  }
}

TEST(RobotExclusion, TheNearestLinkWithinTheMarginDecides) {
  // Two links side by side, the left one nearer: a reading between their depths next to both
  // is behind the near link, so the robot's.
  Image<std::uint32_t> robot(30, 5, 0u);
  Image<std::uint16_t> depth(30, 5, std::uint16_t{850});
  for (int y = 0; y < 5; ++y) {
    robot.at(10, y) = 800;
    robot.at(14, y) = 900;
  }
  const auto out = robot_exclusion(robot, depth, 0.001f, {.margin_px = 3, .in_front_m = 0.006});
  EXPECT_NE(out.at(12, 2), 0u) << "behind the link at 800 mm, 2 px away";
  EXPECT_EQ(out.at(17, 2), 0u) << "in front of the far link, out of the near one's reach";
  EXPECT_EQ(out.at(25, 2), 0u) << "beyond the margin";
}

TEST(RobotExclusion, NoSelfMaskOrNoRobotInViewExcludesNothingAndSizesMustAgree) {
  const Image<std::uint16_t> depth(10, 10, std::uint16_t{700});
  EXPECT_TRUE(robot_exclusion({}, depth, 0.001f).pixels.empty());
  EXPECT_TRUE(robot_exclusion(Image<std::uint32_t>(10, 10, 0u), depth, 0.001f).pixels.empty());
  EXPECT_THROW(robot_exclusion(Image<std::uint32_t>(10, 9, 1u), depth, 0.001f), std::invalid_argument);
}

}  // namespace
}  // namespace slamm::objects
