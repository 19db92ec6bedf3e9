// The evaluation of discovery on hand-made masks: the paper's pixel precision/recall (section
// VI-A), per-item coverage and per-segment purity, LIBSVX's 3D undersegmentation error and
// boundary recall (Xu & Corso 2012), and the precision/recall plot (the paper's Fig. 10).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "host/discovery/ground_truth.h"
#include "host/discovery/pixel_pr.h"
#include "host/discovery/pr_plot.h"
#include "host/discovery/supervoxel_metrics.h"
#include "host/sim/render_world.h"

namespace slamm {
namespace {

using namespace slamm::discovery;
using Mask = cv::Mat_<std::uint16_t>;

TEST(GroundTruthIds, MatchTheSimulatorsMasks) {
  EXPECT_EQ(robot_mask_id(0), kRobotMaskBase);
  EXPECT_TRUE(is_object_id(static_cast<std::uint16_t>(object_mask_id(0))));
  EXPECT_TRUE(is_object_id(static_cast<std::uint16_t>(object_mask_id(5))));
  EXPECT_TRUE(is_robot_id(static_cast<std::uint16_t>(robot_mask_id(3))));
  EXPECT_FALSE(is_object_id(0));
  // Decals (the paper sheet) are scene items: the evaluation counts them like objects.
  EXPECT_EQ(decal_mask_id(0), kDecalMaskBase);
  EXPECT_TRUE(is_object_id(static_cast<std::uint16_t>(decal_mask_id(0))));
  EXPECT_TRUE(is_decal_id(static_cast<std::uint16_t>(decal_mask_id(2))));
  EXPECT_FALSE(is_decal_id(static_cast<std::uint16_t>(object_mask_id(5))));
  EXPECT_FALSE(is_robot_id(static_cast<std::uint16_t>(decal_mask_id(0))));
  EXPECT_LT(object_mask_id(100), decal_mask_id(0));
}

TEST(PixelPr, ADecalIsASceneItemLikeAnObject) {
  Mask truth(10, 10, std::uint16_t{0});
  truth(cv::Rect(0, 0, 5, 4)) = static_cast<std::uint16_t>(decal_mask_id(0));  // the sheet, 20 px
  truth(cv::Rect(6, 6, 2, 2)) = 1;                                             // an object, 4 px
  cv::Mat1i d(10, 10, -1);
  d(cv::Rect(0, 0, 5, 4)) = 3;  // the sheet found
  const FramePr r = frame_pr(d, truth);
  EXPECT_EQ(r.truth, 24u);
  EXPECT_EQ(r.called, 20u);
  EXPECT_EQ(r.matched, 20u);
  EXPECT_DOUBLE_EQ(r.precision, 1.0);
  EXPECT_DOUBLE_EQ(r.recall, 20.0 / 24.0);
}

// Object 1 in rows 0-3 x cols 0-3, object 2 in rows 6-7 x cols 6-7, the robot along row 9.
Mask truth_10x10() {
  Mask m(10, 10, std::uint16_t{0});
  m(cv::Rect(0, 0, 4, 4)) = 1;
  m(cv::Rect(6, 6, 2, 2)) = 2;
  m(cv::Rect(0, 9, 10, 1)) = kRobotMaskBase;
  return m;
}

// Segment 7: rows 0-4 x cols 0-2 (12 px on object 1, 3 off); segment 10: 2 px of object 1
// (rows 0-1, col 3) and all 4 of object 2, so it matches object 2; segment 9: robot pixels only.
cv::Mat1i discovered_10x10() {
  cv::Mat1i d(10, 10, -1);
  d(cv::Rect(0, 0, 3, 5)) = 7;
  d(cv::Rect(3, 0, 1, 2)) = 10;
  d(cv::Rect(6, 6, 2, 2)) = 10;
  d(cv::Rect(0, 9, 5, 1)) = 9;
  return d;
}

TEST(PixelPr, EachSegmentScoresOnTheObjectItOverlapsMostAndRobotPixelsCountForNeither) {
  const FramePr r = frame_pr(discovered_10x10(), truth_10x10());
  EXPECT_EQ(r.called, 21u);   // 15 + 6; the robot's 5 left out
  EXPECT_EQ(r.matched, 16u);  // 12 + 4; segment 10's 2 px of object 1 are wrong
  EXPECT_EQ(r.truth, 20u);    // 16 + 4
  EXPECT_DOUBLE_EQ(r.precision, 16.0 / 21.0);
  EXPECT_DOUBLE_EQ(r.recall, 0.8);
  EXPECT_DOUBLE_EQ(r.f1, 2 * (16.0 / 21.0) * 0.8 / (16.0 / 21.0 + 0.8));
}

TEST(PixelPr, EmptyCases) {
  const FramePr nothing_called = frame_pr(cv::Mat1i(10, 10, -1), truth_10x10());
  EXPECT_DOUBLE_EQ(nothing_called.precision, 1.0);
  EXPECT_DOUBLE_EQ(nothing_called.recall, 0.0);
  EXPECT_DOUBLE_EQ(nothing_called.f1, 0.0);
  const FramePr no_objects = frame_pr(cv::Mat1i(10, 10, -1), Mask(10, 10, std::uint16_t{0}));
  EXPECT_DOUBLE_EQ(no_objects.precision, 1.0);
  EXPECT_DOUBLE_EQ(no_objects.recall, 1.0);
  const FramePr all_wrong = frame_pr(cv::Mat1i(10, 10, 3), Mask(10, 10, std::uint16_t{0}));
  EXPECT_DOUBLE_EQ(all_wrong.precision, 0.0);
  EXPECT_THROW(frame_pr(cv::Mat1i(5, 10, -1), truth_10x10()), std::invalid_argument);
}

TEST(PixelPr, VideoMeansArePerFrameMeans) {
  const VideoPr v = video_pr({discovered_10x10(), cv::Mat1i(10, 10, -1)}, {truth_10x10(), truth_10x10()});
  ASSERT_EQ(v.frames.size(), 2u);
  EXPECT_DOUBLE_EQ(v.precision_mean, (16.0 / 21.0 + 1.0) / 2);
  EXPECT_DOUBLE_EQ(v.recall_mean, 0.4);
  EXPECT_THROW(video_pr({discovered_10x10()}, {}), std::invalid_argument);
}

TEST(ItemCoverage, PerItemRecallByTheSameMatchingAsThePixelPr) {
  // Frame 0 as above; frame 1 finds nothing.
  const std::vector<ItemCoverage> items =
      item_coverage({discovered_10x10(), cv::Mat1i(10, 10, -1)}, {truth_10x10(), truth_10x10()});
  ASSERT_EQ(items.size(), 2u) << "objects 1 and 2; the robot is no item";
  EXPECT_EQ(items[0].id, 1);
  EXPECT_EQ(items[0].truth, 32u);
  EXPECT_EQ(items[0].matched, 12u) << "segment 10's 2 px on object 1 count for object 2's segment";
  EXPECT_DOUBLE_EQ(items[0].recall, 12.0 / 32.0);
  EXPECT_EQ(items[1].id, 2);
  EXPECT_EQ(items[1].matched, 4u);
  EXPECT_DOUBLE_EQ(items[1].recall, 0.5);
  EXPECT_THROW(item_coverage({discovered_10x10()}, {}), std::invalid_argument);
}

TEST(SegmentPurity, BackgroundShareAndMainItemOfEachSegment) {
  const std::vector<SegmentPurity> s = segment_purity({discovered_10x10()}, {truth_10x10()});
  ASSERT_EQ(s.size(), 2u) << "segment 9 lies on the robot only: left out";
  EXPECT_EQ(s[0].label, 7);
  EXPECT_EQ(s[0].pixels, 15u);
  EXPECT_EQ(s[0].background, 3u);
  EXPECT_EQ(s[0].item, 1);
  EXPECT_EQ(s[0].item_pixels, 12u);
  EXPECT_DOUBLE_EQ(s[0].background_fraction(), 0.2);
  EXPECT_EQ(s[1].label, 10);
  EXPECT_EQ(s[1].pixels, 6u);
  EXPECT_EQ(s[1].item, 2);
  EXPECT_EQ(s[1].item_pixels, 4u);
  EXPECT_EQ(s[1].background, 0u);
  EXPECT_THROW(segment_purity({discovered_10x10()}, {Mask(5, 5, std::uint16_t{0})}), std::invalid_argument);
}

TEST(PrPlot, DrawsBothPanelsWithEveryCurve) {
  const std::vector<std::string> frames{"000000", "000001", "000002"};
  const std::vector<PrCurve> curves{{"spectral", method_colour("spectral"), {1.0, 0.9, 0.8}, {0.5, 0.6, 0.7}},
                                    {"fh", method_colour("fh"), {0.2, 0.3, 0.4}, {0.9, 0.9, 0.9}}};
  const cv::Mat3b img = draw_pr_plot(curves, frames, "title");
  ASSERT_GT(img.rows, img.cols / 2);
  // Each curve's colour shows in the top (precision) and the bottom (recall) half.
  for (const PrCurve& c : curves) {
    const cv::Vec3b colour(static_cast<std::uint8_t>(c.colour[0]), static_cast<std::uint8_t>(c.colour[1]),
                           static_cast<std::uint8_t>(c.colour[2]));
    for (const cv::Rect half : {cv::Rect(0, 0, img.cols, img.rows / 2), cv::Rect(0, img.rows / 2, img.cols, img.rows / 2)}) {
      cv::Mat1b same;
      cv::inRange(img(half), colour, colour, same);
      EXPECT_GT(cv::countNonZero(same), 100) << c.name;
    }
  }
  EXPECT_THROW(draw_pr_plot({}, frames, "t"), std::invalid_argument);
  EXPECT_THROW(draw_pr_plot({{"short", method_colour("gbh"), {1.0}, {1.0}}}, frames, "t"), std::invalid_argument);
}

// Two ground-truth halves of a 4x4 frame (cols 0-1, cols 2-3) and four supervoxels, one of them
// (s1: rows 2-3 x cols 0-2) leaking over the middle.
Mask halves_4x4() {
  Mask m(4, 4, std::uint16_t{0});
  m(cv::Rect(2, 0, 2, 4)) = 1;
  return m;
}
cv::Mat1i supervoxels_4x4(int offset) {
  cv::Mat1i l(4, 4);
  l(cv::Rect(0, 0, 2, 2)) = offset + 0;
  l(cv::Rect(0, 2, 3, 2)) = offset + 1;
  l(cv::Rect(2, 0, 2, 2)) = offset + 2;
  l(cv::Rect(3, 2, 1, 2)) = offset + 3;
  return l;
}

TEST(Undersegmentation, IsTheMeanLeakOverEachSegment) {
  // g0 (8 px) is rebuilt from s0 + s1 = 10 px: 0.25; g1 from s1 + s2 + s3 = 12 px: 0.5.
  EXPECT_DOUBLE_EQ(undersegmentation_error({supervoxels_4x4(0)}, {halves_4x4()}), 0.375);
  // In 3D the volumes add up over frames: the same ratios, shared ids or not.
  EXPECT_DOUBLE_EQ(undersegmentation_error({supervoxels_4x4(0), supervoxels_4x4(0)}, {halves_4x4(), halves_4x4()}),
                   0.375);
  EXPECT_DOUBLE_EQ(undersegmentation_error({supervoxels_4x4(0), supervoxels_4x4(4)}, {halves_4x4(), halves_4x4()}),
                   0.375);
  cv::Mat1i exact(4, 4, 5);
  exact(cv::Rect(2, 0, 2, 4)) = 6;
  EXPECT_DOUBLE_EQ(undersegmentation_error({exact}, {halves_4x4()}), 0.0);
  EXPECT_DOUBLE_EQ(undersegmentation_error({cv::Mat1i(4, 4, 0)}, {halves_4x4()}), 1.0) << "one supervoxel: 16/8 - 1";
}

// 20x20, left (id 0) and right (id 1) of column `split`.
Mask split_mask(int split) {
  Mask m(20, 20, std::uint16_t{0});
  m(cv::Rect(split, 0, 20 - split, 20)) = 1;
  return m;
}
cv::Mat1i split_labels(int split, int offset = 0) {
  cv::Mat1i l(20, 20, offset);
  l(cv::Rect(split, 0, 20 - split, 20)) = offset + 1;
  return l;
}

TEST(BoundaryRecall, WithinTheTolerance) {
  EXPECT_DOUBLE_EQ(boundary_recall({split_labels(10)}, {split_mask(10)}).spatial, 1.0);
  EXPECT_DOUBLE_EQ(boundary_recall({cv::Mat1i(20, 20, 0)}, {split_mask(10)}).spatial, 0.0);
  EXPECT_DOUBLE_EQ(boundary_recall({split_labels(12)}, {split_mask(10)}, 2).spatial, 1.0) << "2 px off";
  EXPECT_DOUBLE_EQ(boundary_recall({split_labels(12)}, {split_mask(10)}, 1).spatial, 0.0);
  EXPECT_DOUBLE_EQ(boundary_recall({split_labels(13)}, {split_mask(10)}, 2).spatial, 0.0);
}

TEST(BoundaryRecall, BetweenFrameBoundariesCountIn3D) {
  // The truth's boundary moves from column 10 to 11: in frame 0, column 9 is a within-frame
  // boundary and column 10 a between-frame one. Exact tolerance (0 px).
  const MaskVideo truth{split_mask(10), split_mask(11)};
  const BoundaryRecall moving = boundary_recall({split_labels(10), split_labels(11)}, truth, 0);
  EXPECT_DOUBLE_EQ(moving.spatiotemporal, 1.0);
  EXPECT_DOUBLE_EQ(moving.spatial, 1.0);
  // Labels that stay put find frame 0's within-frame boundary only: 20 of 60 boundary voxels.
  const BoundaryRecall still = boundary_recall({split_labels(10), split_labels(10)}, truth, 0);
  EXPECT_DOUBLE_EQ(still.spatiotemporal, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(still.spatial, 0.5);
  // A per-frame segmentation (no id shared between frames) is a between-frame boundary everywhere.
  const BoundaryRecall per_frame = boundary_recall({split_labels(10), split_labels(10, 2)}, truth, 0);
  EXPECT_DOUBLE_EQ(per_frame.spatiotemporal, 2.0 / 3.0);
  EXPECT_THROW(boundary_recall({split_labels(10)}, truth), std::invalid_argument);
}

}  // namespace
}  // namespace slamm
