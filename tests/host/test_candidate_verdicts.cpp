// Motion verification's decision: candidate footprints in the image, and verdicts from motion
// masks over frames.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "host/pipeline/candidate_box.h"
#include "host/verify/candidate_verdicts.h"

namespace slamm {
namespace {

const Intrinsics kCamera{500, 500, 319.5f, 239.5f, 640, 480};

// A 10 cm cube whose centre lies 1 m in front of the camera (camera = world frame), x metres right.
OrientedBox cube(double x) {
  OrientedBox b;
  b.centre = {x, 0, 1.0};
  b.extents = {0.1, 0.1, 0.1};
  return b;
}

TEST(CandidateFootprint, IsTheProjectedBox) {
  const auto mask = box_footprint(cube(0), Pose::Identity(), kCamera);
  ASSERT_TRUE(mask);
  // The near face (z = 0.95 m) bounds the projection: a square of 2 * 500 * 0.05 / 0.95 px.
  const double side = 2 * 500 * 0.05 / 0.95;
  EXPECT_NEAR(cv::countNonZero(*mask), side * side, 2 * 2 * side);
  EXPECT_EQ((*mask)(240, 320), 255);
  EXPECT_EQ((*mask)(240, 380), 0);
  // Rotating the camera 90 degrees about y turns the box out of view; moving it behind the camera too.
  Pose turned = Pose::Identity();
  turned.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_FALSE(box_footprint(cube(0), turned, kCamera));
  OrientedBox behind = cube(0);
  behind.centre.z() = -1;
  EXPECT_FALSE(box_footprint(behind, Pose::Identity(), kCamera));
  EXPECT_FALSE(box_footprint(cube(5), Pose::Identity(), kCamera));  // far to the right, outside the image
}

TEST(CandidateVerdicts, VerifiesTheCandidateThatMovesAndNotTheOther) {
  CandidateVerdicts verdicts({cube(-0.2), cube(0.2)}, kCamera);
  const auto left = *box_footprint(cube(-0.2), Pose::Identity(), kCamera);
  cv::Mat1b motion(480, 640, std::uint8_t{0});
  // Motion over the left half of candidate 0's footprint, and a speck over candidate 1 (below
  // min_pixels), in three frames.
  const cv::Rect box = cv::boundingRect(left);
  motion(cv::Rect(box.x, box.y, box.width / 2, box.height)).setTo(255);
  cv::circle(motion, {320 + 100, 240}, 4, cv::Scalar(255), cv::FILLED);
  for (int frame = 10; frame < 12; ++frame) verdicts.observe(frame, motion, Pose::Identity());
  EXPECT_FALSE(verdicts.verified(0)) << "two frames are not yet enough";
  verdicts.observe(12, motion, Pose::Identity());
  EXPECT_TRUE(verdicts.verified(0));
  EXPECT_FALSE(verdicts.verified(1));
  EXPECT_EQ(verdicts.evidence()[0].first_moving_frame, 10);
  EXPECT_NEAR(verdicts.evidence()[0].max_share, 0.5, 0.05);
  EXPECT_EQ(verdicts.evidence()[1].frames_seen, 3);
  EXPECT_LT(verdicts.evidence()[1].max_share, 0.05);
  EXPECT_THROW(verdicts.observe(13, cv::Mat1b(10, 10, std::uint8_t{0}), Pose::Identity()), std::invalid_argument);
}

TEST(CandidateVerdicts, OnlyTheManipulatedCandidateGathersEvidence) {
  CandidateVerdicts verdicts({cube(-0.2), cube(0.2)}, kCamera);
  const cv::Mat1b motion(480, 640, std::uint8_t{255});
  for (int frame = 0; frame < 3; ++frame) verdicts.observe(frame, motion, Pose::Identity(), 1);
  EXPECT_FALSE(verdicts.verified(0));
  EXPECT_EQ(verdicts.evidence()[0].frames_seen, 0);
  EXPECT_TRUE(verdicts.verified(1));
}

TEST(DistinctCandidates, OneObjectWithTwoLabelsIsOneCandidate) {
  // Candidates 0 and 2 are one 10 cm cube seen as two segments 2 cm apart; 1 stands 20 cm away.
  OrientedBox a = cube(0), b = cube(0.2), c = cube(0.02);
  EXPECT_EQ(distinct_candidates({a, b, c}, {500, 800, 900}), (std::vector<std::size_t>{1, 2}));
  EXPECT_EQ(distinct_candidates({a, b, c}, {950, 800, 900}), (std::vector<std::size_t>{0, 1}));
  // Two cubes side by side (12 cm apart) stay two.
  EXPECT_EQ(distinct_candidates({a, cube(0.12)}, {1, 1}), (std::vector<std::size_t>{0, 1}));
}

}  // namespace
}  // namespace slamm
