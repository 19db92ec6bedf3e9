// The candidate step shared by every discovery method: the support plane from depth, then the
// segments of object size that stand on it, with their contours and 3D shape - on a ray-cast
// table-top whose ideal segmentation is known.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <random>

#include "host/discovery/candidates.h"
#include "host/discovery/support_plane.h"
#include "tests/discovery/synthetic_table.h"
#include "tests/support/seed.h"

namespace slamm {
namespace {

using namespace slamm::discovery;
using test::kBox;
using test::kTablePatch;

const Eigen::Vector3d kCamera(0, -0.7, 0.8);

const Candidate* find_label(const std::vector<Candidate>& cs, int label) {
  for (const auto& c : cs)
    if (c.label == label) return &c;
  return nullptr;
}

TEST(SupportPlane, RansacFindsTheTableTopUnderNoise) {
  std::mt19937 rng(test::fresh_seed());
  const auto scene = test::synthetic_table({kCamera}, 0.002, rng);
  const auto plane = fit_support_plane(scene.video);
  ASSERT_TRUE(plane);
  EXPECT_GT(plane->normal.z(), 0.9999) << "normal " << plane->normal.transpose() << " points up, to the camera";
  EXPECT_NEAR(plane->offset, 0.0, 0.002);
  EXPECT_GT(plane->inlier_fraction, 0.5);
  EXPECT_NEAR(plane->height(Eigen::Vector3d(0.3, 0.2, 0.05)), 0.05, 0.002);
}

TEST(SupportPlane, NoneWithoutDepth) {
  std::mt19937 rng(test::fresh_seed());
  auto scene = test::synthetic_table({kCamera}, 0, rng);
  scene.video.frames[0].depth.setTo(0);
  EXPECT_FALSE(fit_support_plane(scene.video));
}

TEST(Candidates, TheBoxAndTheFlatPatchButNotTheTableTheFloorOrTheFloorPatch) {
  std::mt19937 rng(test::fresh_seed());
  const auto scene = test::synthetic_table({kCamera}, 0.001, rng);
  const auto plane = fit_support_plane(scene.video);
  ASSERT_TRUE(plane);
  const auto cs = extract_candidates(scene.video, scene.labels, *plane);
  ASSERT_EQ(cs.size(), 2u) << "the box and the table patch lying flat inside the view (like the paper's white "
                              "sheet); the floor patch is below the table, the table far too large";
  const Candidate* box = find_label(cs, kBox);
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->id, 0);
  ASSERT_NE(find_label(cs, kTablePatch), nullptr);
  EXPECT_LT(find_label(cs, kTablePatch)->height_m, 0.01);
  // Seen from above and in front: the top and the front face, so the x and y extents are full
  // and the height is the box's, less the percentiles' trim (2 %).
  EXPECT_NEAR(box->extents_m.x(), 0.10, 0.01);
  EXPECT_NEAR(box->extents_m.y(), 0.08, 0.01);
  EXPECT_NEAR(box->extents_m.z(), 0.08, 0.01);
  EXPECT_GT(std::abs(box->axes_world.col(0).x()), 0.99) << "the major axis is the box's long side (x)";
  EXPECT_NEAR(box->height_m, 0.08, 0.006);
  EXPECT_NEAR(box->centroid_world.x(), 0.0, 0.005);
  EXPECT_GT(box->centroid_world.y(), -0.04);
  EXPECT_LT(box->centroid_world.y(), 0.04);
  EXPECT_GT(box->centroid_world.z(), 0.0);
  EXPECT_LT(box->centroid_world.z(), 0.08);
  // One outer contour in the one frame, enclosing the segment's area (Teh-Chin keeps corners).
  ASSERT_EQ(box->contours.size(), 1u);
  ASSERT_EQ(box->contours.at(0).size(), 1u);
  const double pixels = static_cast<double>(cv::countNonZero(scene.labels[0] == kBox));
  EXPECT_EQ(box->pixel_count, static_cast<std::size_t>(pixels));
  EXPECT_NEAR(cv::contourArea(box->contours.at(0)[0]), pixels, 0.1 * pixels);
}

TEST(Candidates, FlatThingsCountOnlyInsideTheViewAndOnlyWhenAdmitted) {
  std::mt19937 rng(test::fresh_seed());
  auto scene = test::synthetic_table({kCamera}, 0.001, rng);
  const auto plane = fit_support_plane(scene.video);
  ASSERT_TRUE(plane);
  // A piece of the table top of object size cut by the view's bottom-left corner: what a method
  // that splits the table leaves at the image border. Flat and at the border: not a candidate.
  constexpr int kTablePiece = 6;
  cv::Mat1i& l = scene.labels[0];
  const cv::Rect corner(0, l.rows - 30, 40, 30);
  int piece = 0;
  for (int y = corner.y; y < corner.br().y; ++y)
    for (int x = corner.x; x < corner.br().x; ++x)
      if (l(y, x) == test::kTable) l(y, x) = kTablePiece, ++piece;
  ASSERT_GT(piece, 600) << "the corner must show the table";
  const auto cs = extract_candidates(scene.video, scene.labels, *plane);
  ASSERT_EQ(cs.size(), 2u);
  EXPECT_EQ(cs[0].label, kBox) << "ids follow the labels";
  EXPECT_EQ(cs[1].label, kTablePatch);
  EXPECT_EQ(cs[1].id, 1);
  EXPECT_EQ(find_label(cs, kTablePiece), nullptr) << "a flat piece at the image border is the table";
  // The same piece, were it allowed to touch the border in every frame, would count.
  CandidateParams border_ok;
  border_ok.max_flat_border_share = 1.0;
  EXPECT_NE(find_label(extract_candidates(scene.video, scene.labels, *plane, border_ok), kTablePiece), nullptr);
  // Without flat items, the box alone.
  CandidateParams no_flat;
  no_flat.admit_flat = false;
  const auto only_box = extract_candidates(scene.video, scene.labels, *plane, no_flat);
  ASSERT_EQ(only_box.size(), 1u);
  EXPECT_EQ(only_box[0].label, kBox);
}

TEST(Candidates, ASpatioTemporalSegmentIsOneCandidateWithAContourPerFrameInOneWorldFrame) {
  std::mt19937 rng(test::fresh_seed());
  const auto scene = test::synthetic_table({kCamera, kCamera + Eigen::Vector3d(0.15, 0.05, 0)}, 0.001, rng);
  const auto plane = fit_support_plane(scene.video);
  ASSERT_TRUE(plane);
  const auto cs = extract_candidates(scene.video, scene.labels, *plane);
  const Candidate* box = find_label(cs, kBox);
  ASSERT_NE(box, nullptr);
  EXPECT_EQ(box->contours.size(), 2u);
  EXPECT_NEAR(box->extents_m.x(), 0.10, 0.01) << "both views' points meet in the world frame";
  EXPECT_NEAR(box->extents_m.y(), 0.08, 0.01);
}

TEST(Candidates, LabelVideoOfTheCandidatesKeepsOnlyTheirPixels) {
  std::mt19937 rng(test::fresh_seed());
  const auto scene = test::synthetic_table({kCamera}, 0.001, rng);
  const auto plane = fit_support_plane(scene.video);
  ASSERT_TRUE(plane);
  const auto cs = extract_candidates(scene.video, scene.labels, *plane);
  const LabelVideo called = candidate_label_video(scene.labels, cs);
  ASSERT_EQ(called.size(), 1u);
  EXPECT_EQ(cv::countNonZero(called[0] == kBox), cv::countNonZero(scene.labels[0] == kBox));
  EXPECT_EQ(cv::countNonZero(called[0] == test::kTable), 0);
  // Every pixel is unlabelled or one of the candidates' (the box, and the flat patch now that flat
  // items on the plane are admitted).
  int kept = cv::countNonZero(called[0] == -1);
  for (const Candidate& c : cs) {
    EXPECT_EQ(cv::countNonZero(called[0] == c.label), cv::countNonZero(scene.labels[0] == c.label));
    kept += cv::countNonZero(called[0] == c.label);
  }
  EXPECT_EQ(kept, test::kWidth * test::kHeight);
}

TEST(Candidates, MismatchedLabelsAreRejected) {
  std::mt19937 rng(test::fresh_seed());
  const auto scene = test::synthetic_table({kCamera}, 0, rng);
  const auto plane = fit_support_plane(scene.video);
  ASSERT_TRUE(plane);
  EXPECT_THROW(extract_candidates(scene.video, LabelVideo{}, *plane), std::invalid_argument);
  EXPECT_THROW(extract_candidates(scene.video, LabelVideo{cv::Mat1i(10, 10, 0)}, *plane), std::invalid_argument);
}

}  // namespace
}  // namespace slamm
