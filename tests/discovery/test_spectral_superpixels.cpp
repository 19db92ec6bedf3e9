// D on a synthetic video with exact ground truth: coloured rectangles moving over a textured
// background, fresh placements each run (tests/discovery/moving_rectangles.h).
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <stdexcept>

#include "host/discovery/spectral_superpixels.h"
#include "tests/discovery/moving_rectangles.h"
#include "tests/support/seed.h"

namespace slamm::discovery {
namespace {

TEST(SpectralSuperpixels, MergedSegmentsAlignWithMovingRectanglesInAllFrames) {
  std::mt19937 rng(test::fresh_seed());
  // Small enough for the sanitizer build: 4 frames of 240x180 (a 60x45 working video).
  const test::MovingRectangles scene = test::moving_rectangles(rng, 4, 3, 240, 180);
  SpectralParams p;
  p.seed = static_cast<std::uint32_t>(rng());
  p.superpixels = 80;
  SpectralTimings time;
  const LabelVideo labels = spectral_segments(scene.video, p, MergeParams{}, &time);
  check_labels(scene.video, labels);
  std::set<int> used;
  for (const test::RectangleMatch& m : test::match_rectangles(scene, labels)) {
    EXPECT_GE(m.coverage, 0.9);
    EXPECT_GE(m.worst_frame_coverage, 0.85) << "the segment must span every frame";
    EXPECT_GE(m.precision, 0.9) << "the segment must not spill into the background";
    EXPECT_TRUE(used.insert(m.segment).second) << "two rectangles in one segment";
  }
  EXPECT_GT(time.eigen, 0);
  EXPECT_GT(time.merge, 0);
}

TEST(SpectralSuperpixels, SuperpixelsAreCompactDeterministicAndFinerThanTheMerge) {
  std::mt19937 rng(test::fresh_seed());
  const test::MovingRectangles scene = test::moving_rectangles(rng, 3, 2, 200, 150);
  SpectralParams p;
  p.seed = static_cast<std::uint32_t>(rng());
  p.superpixels = 40;
  p.eigenvectors = 20;
  const LabelVideo a = spectral_superpixels(scene.video, p);
  const LabelVideo b = spectral_superpixels(scene.video, p);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t t = 0; t < a.size(); ++t) EXPECT_EQ(cv::countNonZero(a[t] != b[t]), 0) << "same seed, same labels";
  std::set<int> ids;
  for (const cv::Mat1i& l : a)
    for (int y = 0; y < l.rows; ++y)
      for (int x = 0; x < l.cols; ++x) ids.insert(l(y, x));
  EXPECT_EQ(*ids.begin(), 0);
  EXPECT_EQ(*ids.rbegin(), static_cast<int>(ids.size()) - 1) << "ids are compact";
  std::set<int> merged;
  for (const cv::Mat1i& l : merge_superpixels(scene.video, a))
    for (int y = 0; y < l.rows; ++y)
      for (int x = 0; x < l.cols; ++x) merged.insert(l(y, x));
  EXPECT_LT(merged.size(), ids.size());
  // Each rectangle is covered mostly by superpixels of its own (they stop at its edges).
  for (const test::RectangleMatch& m : test::match_rectangles(scene, a)) EXPECT_GE(m.precision, 0.9);
}

TEST(SpectralSuperpixels, RejectsBadInput) {
  std::mt19937 rng(test::fresh_seed());
  test::MovingRectangles scene = test::moving_rectangles(rng, 2, 1, 200, 150);
  SpectralParams p;
  p.downsample = 0;
  EXPECT_THROW(spectral_superpixels(scene.video, p), std::invalid_argument);
  p = {};
  p.downsample = 100;
  EXPECT_THROW(spectral_superpixels(scene.video, p), std::invalid_argument);
  DiscoveryVideo empty;
  EXPECT_THROW(spectral_discovery(empty), std::invalid_argument);
  scene.video.frames[1].depth = cv::Mat1f(10, 10, 0.0f);
  EXPECT_THROW(spectral_discovery(scene.video), std::invalid_argument);
}

}  // namespace
}  // namespace slamm::discovery
