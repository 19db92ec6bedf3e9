// GBH (Grundmann et al. 2010) on the synthetic moving rectangles, and its hierarchy's structure.
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <stdexcept>

#include "host/discovery/gbh.h"
#include "tests/discovery/moving_rectangles.h"
#include "tests/support/seed.h"

namespace slamm::discovery {
namespace {

std::set<int> ids_of(const LabelVideo& labels) {
  std::set<int> ids;
  for (const cv::Mat1i& l : labels)
    for (int y = 0; y < l.rows; ++y)
      for (int x = 0; x < l.cols; ++x) ids.insert(l(y, x));
  return ids;
}

TEST(Gbh, OutputLevelAlignsWithMovingRectanglesInAllFrames) {
  std::mt19937 rng(test::fresh_seed());
  const test::MovingRectangles scene = test::moving_rectangles(rng, 4, 3, 240, 180);
  const LabelVideo labels = gbh_discovery(scene.video);
  check_labels(scene.video, labels);
  // GBH is the weaker baseline, and this bar is lower than D's (test_spectral_superpixels) on
  // purpose: FH on the video volume splits a uniform rectangle into two interleaved pieces
  // about one run in 15 (their internal differences freeze before they meet), and the
  // histogram levels do not always rejoin them before the rectangle merges with the
  // background (SLAMM_TEST_SEED=5002 and 5023 here; 3117697522 at 320x240 and 6 frames). On a
  // scene this simple the output level may also be the over-segmentation itself (its count is
  // the nearest to the target: SLAMM_TEST_SEED=3267298302, the largest piece 0.49). So: at
  // most two segments, each inside the rectangle, that together cover it in every frame.
  std::set<int> used;
  for (const test::RectangleMatch& m : test::match_rectangles(scene, labels, 2)) {
    EXPECT_GE(m.coverage, 0.8);
    EXPECT_GE(m.worst_frame_coverage, 0.7) << "the segments must span every frame";
    EXPECT_GE(m.precision, 0.8);
    for (int piece : m.pieces) EXPECT_TRUE(used.insert(piece).second) << "two rectangles in one segment";
  }
}

TEST(Gbh, HierarchyCoarsensLevelByLevelAndNests) {
  std::mt19937 rng(test::fresh_seed());
  const test::MovingRectangles scene = test::moving_rectangles(rng, 3, 2, 240, 180);
  GbhParams p;
  const GbhHierarchy h = gbh_hierarchy(scene.video, p);
  ASSERT_GE(h.size(), 2);
  for (int l = 1; l < h.size(); ++l) EXPECT_LT(h.counts[static_cast<std::size_t>(l)], h.counts[static_cast<std::size_t>(l - 1)]);
  LabelVideo below = h.level(0);
  for (int l = 0; l < h.size(); ++l) {
    const LabelVideo level = h.level(l);
    EXPECT_EQ(static_cast<int>(ids_of(level).size()), h.counts[static_cast<std::size_t>(l)]);
    // Nesting: every segment of the level below lies inside one segment of this level.
    std::map<int, int> parent;
    for (std::size_t t = 0; t < level.size(); ++t)
      for (int y = 0; y < level[t].rows; ++y)
        for (int x = 0; x < level[t].cols; ++x) {
          const auto [it, fresh] = parent.emplace(below[t](y, x), level[t](y, x));
          ASSERT_EQ(it->second, level[t](y, x));
        }
    below = level;
  }
  // The output rule: a fixed level, or the count closest to the target.
  p.level = 1;
  EXPECT_EQ(gbh_output_level(h, p), 1);
  p.level = 1000;
  EXPECT_EQ(gbh_output_level(h, p), h.size() - 1);
  p.level = -1;
  p.target_segments = h.counts.back();
  EXPECT_EQ(gbh_output_level(h, p), h.size() - 1);
  p.target_segments = h.counts.front();
  EXPECT_EQ(gbh_output_level(h, p), 0);
  EXPECT_THROW(h.level(h.size()), std::out_of_range);
}

TEST(Gbh, RejectsBadInput) {
  std::mt19937 rng(test::fresh_seed());
  const test::MovingRectangles scene = test::moving_rectangles(rng, 2, 1, 200, 150);
  GbhParams p;
  p.growth = 0.5;
  EXPECT_THROW(gbh_segment(scene.video, p), std::invalid_argument);
  EXPECT_THROW(gbh_discovery(DiscoveryVideo{}), std::invalid_argument);
}

}  // namespace
}  // namespace slamm::discovery
