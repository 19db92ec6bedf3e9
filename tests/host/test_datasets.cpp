// RGB-D data sets behind one interface (frame folders with poses, TUM RGB-D with association
// and ground-truth interpolation) and TUM trajectory files: what they read, checked against
// hand-computed values, and every malformed input an InputError naming the file (and line).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "host/core/input_error.h"
#include "host/core/pose.h"
#include "host/io/frame_folder.h"
#include "host/io/frame_read_ahead.h"
#include "host/io/rgbd_dataset.h"
#include "host/io/trajectory_io.h"
#include "host/io/tum_dataset.h"
#include "tests/support/data.h"
#include "tests/support/expect_input_error.h"
#include "tests/support/random.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

using test::expect_input_error;
using test::TempDir;

constexpr double kDeg = std::numbers::pi / 180.0;

Pose pose_from(const Eigen::Vector3d& axis, double degrees, const Eigen::Vector3d& t) {
  Pose p = Pose::Identity();
  p.linear() = Eigen::AngleAxisd(degrees * kDeg, axis.normalized()).toRotationMatrix();
  p.translation() = t;
  return p;
}

// A 4x4 in the 7-Scenes text layout, rounded to 7 significant digits as that data set is, so
// that the reader's orthonormalisation has something to remove.
std::string matrix_text(const Eigen::Matrix4d& m) {
  std::string text;
  for (int r = 0; r < 4; ++r) {
    text += fmt::format("{:.7e}\t{:.7e}\t{:.7e}\t{:.7e}\n", m(r, 0), m(r, 1), m(r, 2), m(r, 3));
  }
  return text;
}

void write_depth(const std::filesystem::path& p, int w, int h, std::uint16_t value = 1000) {
  ASSERT_TRUE(cv::imwrite(p.string(), cv::Mat(h, w, CV_16UC1, cv::Scalar(value))));
}

void write_colour(const std::filesystem::path& p, int w, int h) {
  ASSERT_TRUE(cv::imwrite(p.string(), cv::Mat(h, w, CV_8UC3, cv::Scalar(10, 20, 30))));
}

// A frame folder with 8x6 images and the given frame numbers; no pose files.
void write_frame_folder(const TempDir& dir, const std::vector<int>& numbers) {
  dir.write("camera-intrinsics.txt", "5 0 4 0 5 3 0 0 1\n");
  for (int n : numbers) {
    write_depth(dir.path() / fmt::format("frame-{:06d}.depth.png", n), 8, 6, static_cast<std::uint16_t>(1000 + n));
    write_colour(dir.path() / fmt::format("frame-{:06d}.color.png", n), 8, 6);
  }
}

std::filesystem::path pose_file(const TempDir& dir, int n) {
  return dir.path() / fmt::format("frame-{:06d}.pose.txt", n);
}

void expect_pose_near(const Pose& actual, const Pose& expected, double tolerance) {
  EXPECT_LT((actual.translation() - expected.translation()).norm(), tolerance)
      << actual.translation().transpose() << " vs " << expected.translation().transpose();
  EXPECT_LT((actual.linear() - expected.linear()).cwiseAbs().maxCoeff(), tolerance) << actual.linear() << "\nvs\n"
                                                                                     << expected.linear();
}

// ---------------------------------------------------------------------------------------------
// Frame folders

TEST(FrameFolderPoses, ReadsOrthonormalizedPosesAndTimestampsFromFrameNumbers) {
  TempDir dir;
  write_frame_folder(dir, {10, 11, 13});
  const std::vector<Pose> truth = {pose_from({1, 2, 3}, 40, {0.5, -1.25, 2}), pose_from({0, 0, 1}, -170, {1, 2, 3}),
                                   pose_from({-1, 0.5, 0.2}, 95, {-0.01, 0, 7})};
  dir.write("frame-000010.pose.txt", matrix_text(truth[0].matrix()));
  dir.write("frame-000011.pose.txt", matrix_text(truth[1].matrix()));
  dir.write("frame-000013.pose.txt", matrix_text(truth[2].matrix()));
  const io::FrameFolder folder(dir.path());
  ASSERT_EQ(folder.size(), 3u);
  EXPECT_TRUE(folder.has_ground_truth());
  EXPECT_DOUBLE_EQ(folder.depth_scale(), 0.001);
  EXPECT_EQ(folder.path(), dir.path());
  const double expected_time[] = {10 / 30.0, 11 / 30.0, 13 / 30.0};
  for (std::size_t i = 0; i < 3; ++i) {
    const auto frame = folder.load(i);
    EXPECT_DOUBLE_EQ(frame.timestamp, expected_time[i]);
    ASSERT_TRUE(frame.ground_truth.has_value());
    expect_pose_near(*frame.ground_truth, truth[i], 1e-6);
    // Rounding removed: the stored rotation is orthonormal to machine precision.
    const Eigen::Matrix3d r = frame.ground_truth->linear();
    EXPECT_LT((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  }
}

TEST(FrameFolderPoses, AFolderWithoutPosesHasNoGroundTruth) {
  TempDir dir;
  write_frame_folder(dir, {0, 1});
  const io::FrameFolder folder(dir.path(), 0.0002);
  EXPECT_FALSE(folder.has_ground_truth());
  EXPECT_DOUBLE_EQ(folder.depth_scale(), 0.0002);
  const auto frame = folder.load(1);
  EXPECT_FALSE(frame.ground_truth.has_value());
  EXPECT_DOUBLE_EQ(frame.timestamp, 1 / 30.0);
  EXPECT_EQ(frame.depth.at(0, 0), 1001);
}

// `slamm sim` records at its camera's rate (20 Hz) and says so in frame-rate.txt; without
// it a folder is 7-Scenes' 30 Hz (the previous test).
TEST(FrameFolderRate, TimestampsFollowFrameRateTxt) {
  TempDir dir;
  write_frame_folder(dir, {0, 1, 7});
  dir.write("frame-rate.txt", "20\n");
  const io::FrameFolder folder(dir.path());
  EXPECT_DOUBLE_EQ(folder.rate(), 20.0);
  EXPECT_DOUBLE_EQ(folder.load(1).timestamp, 0.05);
  EXPECT_DOUBLE_EQ(folder.load(2).timestamp, 7 / 20.0);
}

TEST(FrameFolderRate, RejectsAMalformedFrameRateTxt) {
  TempDir dir;
  write_frame_folder(dir, {0, 1});
  const auto bad = dir.path() / "frame-rate.txt";
  for (const auto& [text, problem] : std::vector<std::pair<std::string, std::string>>{
           {"", "found 0"},
           {"20 30\n", "found 2"},
           {"fast\n", "'fast' is not a number"},
           {"0\n", "must be positive"},
           {"-20\n", "must be positive"},
           {"inf\n", "must be positive and finite"}}) {
    SCOPED_TRACE(text);
    dir.write("frame-rate.txt", text);
    expect_input_error([&] { io::FrameFolder f(dir.path()); }, bad, problem);
  }
}

TEST(FrameFolderPoses, SomePosesMissingNamesTheFirstMissingFile) {
  TempDir dir;
  write_frame_folder(dir, {0, 1, 2, 3});
  const std::string identity = matrix_text(Eigen::Matrix4d::Identity());
  dir.write("frame-000000.pose.txt", identity);
  dir.write("frame-000002.pose.txt", identity);
  expect_input_error([&] { io::FrameFolder f(dir.path()); }, pose_file(dir, 1), "pose file missing (2 of the 4");
}

TEST(FrameFolderPoses, RejectsMalformedPoseFiles) {
  TempDir dir;
  write_frame_folder(dir, {0, 1});
  const std::string identity = matrix_text(Eigen::Matrix4d::Identity());
  dir.write("frame-000000.pose.txt", identity);
  const auto bad = pose_file(dir, 1);
  const auto expect_bad = [&](const std::string& text, const std::string& problem) {
    SCOPED_TRACE(text);
    dir.write(bad.filename().string(), text);
    expect_input_error([&] { io::FrameFolder f(dir.path()); }, bad, problem);
  };
  expect_bad("1 0 0 0\n0 1 0 0\n0 0 nan 0\n0 0 0 1\n", "non-finite");
  expect_bad("1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0\n", "16 numbers), found 15");
  expect_bad(identity + "1\n", "16 numbers), found 17");
  expect_bad("1 0 0 0\n0 1 0 0\n0 0 one 0\n0 0 0 1\n", "'one' is not a number");
  expect_bad("1.1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0 0 1\n", "not orthonormal");
  expect_bad("1 0 0 0\n0 1 0 0\n0 0 -1 0\n0 0 0 1\n", "reflection");
  expect_bad("1 0 0 0\n0 1 0 0\n0 0 1 0\n0 0.5 0 1\n", "last row");
  // Fixed again, the folder opens.
  dir.write(bad.filename().string(), identity);
  EXPECT_TRUE(io::FrameFolder(dir.path()).has_ground_truth());
}

TEST(FrameFolderPoses, ReadsTheRealDataSetWithGroundTruth) {
  SLAMM_REQUIRE_REDKITCHEN(dir);
  const auto dataset = io::open_dataset(dir);
  ASSERT_NE(dynamic_cast<const io::FrameFolder*>(dataset.get()), nullptr) << "Auto picks the frame folder";
  ASSERT_EQ(dataset->size(), 50u);
  EXPECT_TRUE(dataset->has_ground_truth());
  EXPECT_DOUBLE_EQ(dataset->depth_scale(), 0.001);
  EXPECT_EQ(dataset->intrinsics().width, 640);
  EXPECT_FLOAT_EQ(dataset->intrinsics().fx, 585.0f);
  const auto& folder = dynamic_cast<const io::FrameFolder&>(*dataset);
  for (std::size_t i = 0; i < folder.size(); ++i) {
    SCOPED_TRACE(folder.id(i));
    ASSERT_TRUE(folder.ground_truth(i).has_value());
  }
  const auto frame = dataset->load(0);
  EXPECT_EQ(frame.id, "000150");
  EXPECT_DOUBLE_EQ(frame.timestamp, 5.0);
  ASSERT_TRUE(frame.ground_truth.has_value());
  // frame-000150.pose.txt, as written there; orthonormalising its rotation (1.5e-4 off) moves
  // entries by up to ~1e-4.
  Eigen::Matrix4d m;
  m << 0.70352107, 0.31905547, -0.63492483, -0.91287065, -0.37097296, 0.92696339, 0.054754097, -0.34388667,
      0.60605687, 0.19703214, 0.77053267, 0.75986093, 0, 0, 0, 1;
  EXPECT_LT((frame.ground_truth->matrix() - m).cwiseAbs().maxCoeff(), 2e-4);
  // The camera moves about 0.25 m over the 50 frames (SOURCE.md); consecutive poses are close.
  const auto last = dataset->load(49);
  ASSERT_TRUE(last.ground_truth.has_value());
  const double travel = (last.ground_truth->translation() - frame.ground_truth->translation()).norm();
  EXPECT_GT(travel, 0.05);
  EXPECT_LT(travel, 1.0);
}

// ---------------------------------------------------------------------------------------------
// open_dataset

TEST(OpenDataset, AutoPicksTheLayoutAndTheDefaultDepthScale) {
  TempDir frames;
  write_frame_folder(frames, {0});
  const auto f = io::open_dataset(frames.path());
  EXPECT_NE(dynamic_cast<const io::FrameFolder*>(f.get()), nullptr);
  EXPECT_DOUBLE_EQ(f->depth_scale(), 0.001);
  EXPECT_DOUBLE_EQ(io::open_dataset(frames.path(), io::DatasetFormat::Frames, 0.0005)->depth_scale(), 0.0005);

  TempDir tum;
  std::filesystem::create_directories(tum.path() / "rgb");
  std::filesystem::create_directories(tum.path() / "depth");
  write_depth(tum.path() / "depth/1.png", 8, 6);
  write_colour(tum.path() / "rgb/1.png", 8, 6);
  tum.write("rgb.txt", "1.0 rgb/1.png\n");
  tum.write("depth.txt", "1.0 depth/1.png\n");
  const auto t = io::open_dataset(tum.path());
  EXPECT_NE(dynamic_cast<const io::TumDataset*>(t.get()), nullptr);
  EXPECT_DOUBLE_EQ(t->depth_scale(), 1.0 / 5000);
  EXPECT_FALSE(t->has_ground_truth());
  EXPECT_DOUBLE_EQ(io::open_dataset(tum.path(), io::DatasetFormat::Auto, 0.001)->depth_scale(), 0.001);
  // Told it is a frame folder, a TUM folder has no frames.
  expect_input_error([&] { io::open_dataset(tum.path(), io::DatasetFormat::Frames); }, tum.path(),
                     "no frame-NNNNNN.depth.png");
}

TEST(OpenDataset, RejectsWhatIsNeitherLayout) {
  TempDir dir;
  expect_input_error([&] { io::open_dataset(dir.path() / "absent"); }, dir.path() / "absent", "not a folder");
  dir.write("rgb.txt", "1.0 rgb/1.png\n");  // depth.txt missing: not TUM
  expect_input_error([&] { io::open_dataset(dir.path()); }, dir.path(),
                     "neither a frame folder (frame-NNNNNN.depth.png) nor a TUM RGB-D folder (rgb.txt, depth.txt)");
  expect_input_error([&] { io::open_dataset(dir.path(), io::DatasetFormat::Tum); }, dir.path() / "depth.txt",
                     "not found");
  write_frame_folder(dir, {0});
  for (const double scale : {0.0, -0.001, std::nan("")}) {
    expect_input_error([&] { io::open_dataset(dir.path(), io::DatasetFormat::Auto, scale); }, dir.path(),
                       "depth scale");
  }
}

// ---------------------------------------------------------------------------------------------
// TUM RGB-D

// A TUM folder: every listed image exists (8x6), the lists are written as given.
struct TumFolder {
  TempDir dir;
  TumFolder(const std::vector<std::string>& colour, const std::vector<std::string>& depth) {
    std::filesystem::create_directories(dir.path() / "rgb");
    std::filesystem::create_directories(dir.path() / "depth");
    std::string rgb_list = "# colour images\n# timestamp filename\n";
    for (const auto& stamp : colour) {
      write_colour(dir.path() / "rgb" / (stamp + ".png"), 8, 6);
      rgb_list += stamp + " rgb/" + stamp + ".png\n";
    }
    std::string depth_list = "# depth maps\n\n";
    for (const auto& stamp : depth) {
      write_depth(dir.path() / "depth" / (stamp + ".png"), 8, 6);
      depth_list += stamp + " depth/" + stamp + ".png\n";
    }
    dir.write("rgb.txt", rgb_list);
    dir.write("depth.txt", depth_list);
  }
  const std::filesystem::path& path() const { return dir.path(); }
};

TEST(TumDataset, PairsEachDepthFrameWithTheNearestColourWithinTwentyMilliseconds) {
  // depth 1.000: colour 0.990 (10 ms) beats 1.015 (15 ms)
  // depth 1.100: nearest colour 1.125 is 25 ms away -> skipped
  // depth 1.200: colour 1.210 (10 ms) beats 1.185 (15 ms)
  // depth 1.300: colour 1.300 exactly
  // depth 1.500: nearest colour 1.300 -> skipped (past the end of the colour list)
  const TumFolder tum({"1.300", "0.990", "1.015", "1.125", "1.185", "1.210"},  // unsorted on purpose
                      {"1.500", "1.000", "1.100", "1.200", "1.300"});
  const io::TumDataset d(tum.path());
  ASSERT_EQ(d.size(), 3u);
  const char* depth_ids[] = {"1.000", "1.200", "1.300"};
  const char* colour_ids[] = {"0.990", "1.210", "1.300"};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(d.depth_path(i), tum.path() / "depth" / (std::string(depth_ids[i]) + ".png"));
    EXPECT_EQ(d.colour_path(i), tum.path() / "rgb" / (std::string(colour_ids[i]) + ".png"));
    EXPECT_DOUBLE_EQ(d.timestamp(i), std::stod(depth_ids[i]));
  }
  const auto frame = d.load(1);
  EXPECT_EQ(frame.id, "1.200");
  EXPECT_DOUBLE_EQ(frame.timestamp, 1.2);
  EXPECT_EQ(frame.depth.at(3, 2), 1000);
  EXPECT_EQ(frame.rgba.width, 8);
  EXPECT_FALSE(frame.ground_truth.has_value());
  // No camera-intrinsics.txt: TUM's documented default K, with the images' size.
  EXPECT_FLOAT_EQ(d.intrinsics().fx, 525.0f);
  EXPECT_FLOAT_EQ(d.intrinsics().fy, 525.0f);
  EXPECT_FLOAT_EQ(d.intrinsics().cx, 319.5f);
  EXPECT_FLOAT_EQ(d.intrinsics().cy, 239.5f);
  EXPECT_EQ(d.intrinsics().width, 8);
  EXPECT_EQ(d.intrinsics().height, 6);
}

TEST(TumDataset, ReadsCameraIntrinsicsWhenPresent) {
  TumFolder tum({"1.0"}, {"1.0"});
  tum.dir.write("camera-intrinsics.txt", "517.3 0 318.6\n0 516.5 255.3\n0 0 1\n");
  const io::TumDataset d(tum.path());
  EXPECT_FLOAT_EQ(d.intrinsics().fx, 517.3f);
  EXPECT_FLOAT_EQ(d.intrinsics().cy, 255.3f);
  EXPECT_EQ(d.intrinsics().width, 8);
  tum.dir.write("camera-intrinsics.txt", "517.3 0 318.6\n");
  expect_input_error([&] { io::TumDataset bad(tum.path()); }, tum.path() / "camera-intrinsics.txt", "9 numbers");
}

TEST(TumDataset, InterpolatesGroundTruthBetweenTheBracketingSamples) {
  TumFolder tum({"0.900", "1.000", "1.200", "1.300", "1.400"}, {"0.900", "1.000", "1.200", "1.300", "1.400"});
  // 0.98 identity; 1.03 at (1, 2, -1) turned 90 deg about z; 1.15 identity; 1.30 at (3, 3, 3)
  // turned 60 deg about x. Out of order on purpose; groundtruth.txt is sorted by the reader.
  tum.dir.write("groundtruth.txt",
                "# timestamp tx ty tz qx qy qz qw\n"
                "0.98 0 0 0 0 0 0 1\n"
                "1.03 1 2 -1 0 0 0.70710678 0.70710678\n"
                "1.30 3 3 3 0.5 0 0 0.86602540\n"
                "1.15 0 0 0 0 0 0 1\n");
  const io::TumDataset d(tum.path());
  ASSERT_EQ(d.size(), 5u);
  EXPECT_TRUE(d.has_ground_truth());
  // 0.900: before the first sample.
  EXPECT_FALSE(d.ground_truth(0).has_value());
  // 1.000: 40 % of the way from 0.98 to 1.03: translation 0.4 * (1, 2, -1), rotation 36 deg about z.
  ASSERT_TRUE(d.ground_truth(1).has_value());
  expect_pose_near(*d.ground_truth(1), pose_from({0, 0, 1}, 36, {0.4, 0.8, -0.4}), 1e-7);
  // 1.200: between 1.15 and 1.30, a 0.15 s gap (> 0.1 s): no pose invented.
  EXPECT_FALSE(d.ground_truth(2).has_value());
  // 1.300: exactly a sample.
  ASSERT_TRUE(d.ground_truth(3).has_value());
  expect_pose_near(*d.ground_truth(3), pose_from({1, 0, 0}, 60, {3, 3, 3}), 1e-7);
  // 1.400: after the last sample.
  EXPECT_FALSE(d.ground_truth(4).has_value());
  // load() carries the same pose.
  const auto frame = d.load(1);
  ASSERT_TRUE(frame.ground_truth.has_value());
  expect_pose_near(*frame.ground_truth, *d.ground_truth(1), 1e-15);
}

TEST(TumDataset, InterpolationTakesTheShortWayRound) {
  // 350 deg about x is -10 deg: halfway from identity is -5 deg, not 175 deg.
  const std::vector<io::StampedPose> samples = {{0.0, Pose::Identity()}, {0.05, pose_from({1, 0, 0}, 350, {2, 0, 0})}};
  const auto mid = io::interpolate_pose(samples, 0.025);
  ASSERT_TRUE(mid.has_value());
  expect_pose_near(*mid, pose_from({1, 0, 0}, -5, {1, 0, 0}), 1e-9);
  EXPECT_FALSE(io::interpolate_pose(samples, -0.001).has_value());
  EXPECT_FALSE(io::interpolate_pose(samples, 0.051).has_value());
  EXPECT_FALSE(io::interpolate_pose(samples, 0.025, /*max_gap=*/0.04).has_value());
  EXPECT_FALSE(io::interpolate_pose({}, 0.0).has_value());
}

TEST(TumDataset, GapsOfExactlyTheLimitAtRealTimestampsCount) {
  // At ~1.3e9 s a double resolves ~2e-7 s: 0.1 s and 0.02 s written in the files must not read
  // as slightly more and be refused.
  const std::vector<io::StampedPose> samples = {{1305031102.1, Pose::Identity()},
                                                {1305031102.2, pose_from({0, 1, 0}, 10, {1, 0, 0})}};
  const auto mid = io::interpolate_pose(samples, 1305031102.15);
  ASSERT_TRUE(mid.has_value());
  EXPECT_NEAR(mid->translation().x(), 0.5, 1e-5);
  const TumFolder tum({"1305031102.120000"}, {"1305031102.100000", "1305031102.079999"});
  const io::TumDataset d(tum.path());
  ASSERT_EQ(d.size(), 1u) << "20 ms is paired, 20.001 ms is not";
  EXPECT_EQ(d.load(0).id, "1305031102.100000");
}

TEST(TumDataset, RejectsMalformedListsNamingFileAndLine) {
  TumFolder tum({"1.0", "2.0"}, {"1.0", "2.0"});
  const auto rgb = tum.path() / "rgb.txt";
  const auto depth = tum.path() / "depth.txt";
  const auto open = [&] { io::TumDataset d(tum.path()); };
  const std::string good_rgb = "1.0 rgb/1.0.png\n2.0 rgb/2.0.png\n";
  const std::string good_depth = "1.0 depth/1.0.png\n2.0 depth/2.0.png\n";

  tum.dir.write("rgb.txt", "# comment\n1.0 rgb/1.0.png\n2.0 rgb/2.0.png extra\n");
  expect_input_error(open, rgb, "line 3: expected timestamp filename (2 fields), found 3");
  tum.dir.write("rgb.txt", "1.0\n");
  expect_input_error(open, rgb, "line 1: expected timestamp filename (2 fields), found 1");
  tum.dir.write("rgb.txt", good_rgb);
  tum.dir.write("depth.txt", "1.0 depth/1.0.png\n2.0s depth/2.0.png\n");
  expect_input_error(open, depth, "line 2: '2.0s' is not a number");
  tum.dir.write("depth.txt", "nan depth/1.0.png\n");
  expect_input_error(open, depth, "line 1: 'nan' is not finite");
  tum.dir.write("depth.txt", "# nothing here\n\n");
  expect_input_error(open, depth, "lists no images");
  // No depth frame within 20 ms of a colour frame: nothing to read.
  tum.dir.write("depth.txt", "1.5 depth/1.0.png\n");
  expect_input_error(open, tum.path(), "no depth frame in depth.txt has a colour frame in rgb.txt within 0.02 s");
  tum.dir.write("depth.txt", good_depth);
  std::filesystem::remove(rgb);
  expect_input_error(open, rgb, "not found");
  tum.dir.write("rgb.txt", good_rgb);
  EXPECT_EQ(io::TumDataset(tum.path()).size(), 2u);
}

TEST(TumDataset, RejectsMalformedGroundTruthNamingTheLine) {
  TumFolder tum({"1.0"}, {"1.0"});
  const auto gt = tum.path() / "groundtruth.txt";
  const auto open = [&] { io::TumDataset d(tum.path()); };
  const std::string good = "0.97 0 0 0 0 0 0 1\n";
  tum.dir.write("groundtruth.txt", good + "1.1 0 0 0 0 0 1\n");
  expect_input_error(open, gt, "line 2: expected timestamp tx ty tz qx qy qz qw (8 fields), found 7");
  tum.dir.write("groundtruth.txt", good + "1.1 0 0 nan 0 0 0 1\n");
  expect_input_error(open, gt, "line 2: 'nan' is not finite");
  tum.dir.write("groundtruth.txt", good + "1.1 0 0 x 0 0 0 1\n");
  expect_input_error(open, gt, "line 2: 'x' is not a number");
  tum.dir.write("groundtruth.txt", "# header\n" + good + "1.1 0 0 0 0 0 0 1.01\n");
  expect_input_error(open, gt, "line 3: quaternion has norm 1.01");
  tum.dir.write("groundtruth.txt", good + "1.1 0 0 0 0 0 0 0.998\n");
  expect_input_error(open, gt, "line 2: quaternion has norm 0.998");
  tum.dir.write("groundtruth.txt", "# header only\n");
  expect_input_error(open, gt, "lists no poses");
  // Within 1e-3 of unit: text rounding, normalised away.
  tum.dir.write("groundtruth.txt", good + "1.03 0 0 0 0 0 0 1.0005\n");
  const io::TumDataset d(tum.path());
  ASSERT_TRUE(d.ground_truth(0).has_value());
  expect_pose_near(*d.ground_truth(0), Pose::Identity(), 1e-12);
}

TEST(TumDataset, FramesMustAgreeInSizeAndHoldDepth) {
  TumFolder tum({"1.0", "2.0", "3.0"}, {"1.0", "2.0", "3.0"});
  const io::TumDataset d(tum.path());
  const auto colour = tum.path() / "rgb" / "2.0.png";
  write_colour(colour, 9, 6);
  expect_input_error([&] { d.load(1); }, colour, "image is 9x6, the data set's depth is 8x6");
  const auto depth = tum.path() / "depth" / "3.0.png";
  write_depth(depth, 8, 7);
  expect_input_error([&] { d.load(2); }, depth, "image is 8x7");
  write_depth(depth, 8, 6, 0);
  expect_input_error([&] { d.load(2); }, depth, "all zero");
  std::filesystem::remove(tum.path() / "depth" / "1.0.png");
  expect_input_error([&] { d.load(0); }, tum.path() / "depth" / "1.0.png", "not found");
}

// ---------------------------------------------------------------------------------------------
// TUM trajectory files

TEST(TrajectoryIo, RoundTripsRandomPosesAtTumTimestamps) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<double> u(-3, 3);
  std::vector<io::StampedPose> written;
  for (int i = 0; i < 40; ++i) {
    Vector6d twist;
    for (auto& v : twist) v = u(rng);
    written.push_back({1305031102.175304 + i / 30.0, exp_se3(twist)});
  }
  TempDir dir;
  const auto path = dir.path() / "trajectory.txt";
  io::write_tum_trajectory(path, written);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1) << "no temporary left";
  const auto read = io::read_tum_trajectory(path);
  ASSERT_EQ(read.size(), written.size());
  for (std::size_t i = 0; i < read.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_NEAR(read[i].timestamp, written[i].timestamp, 1e-6);
    // 9 significant digits: translations of a few metres to ~1e-8 m, rotations to ~1e-8.
    expect_pose_near(read[i].pose, written[i].pose, 1e-7);
  }
}

TEST(TrajectoryIo, WritesOneTumLinePerPose) {
  TempDir dir;
  const auto path = dir.path() / "t.txt";
  const std::vector<io::StampedPose> poses = {{1.5, Pose::Identity()},
                                              {1305031102.175304, pose_from({0, 0, 1}, 90, {1.0 / 3, -2, 0.125})}};
  io::write_tum_trajectory(path, poses);
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "# timestamp tx ty tz qx qy qz qw");
  EXPECT_EQ(lines[1], "1.500000 0 0 0 0 0 0 1");
  EXPECT_EQ(lines[2], "1305031102.175304 0.333333333 -2 0.125 0 0 0.707106781 0.707106781");
  expect_input_error([&] { io::write_tum_trajectory(dir.path() / "no" / "t.txt", poses); },
                     dir.path() / "no" / "t.txt", "cannot open");
}

TEST(TrajectoryIo, ReadingValidatesLikeGroundTruth) {
  TempDir dir;
  const auto bad = [&](const std::string& text, const std::string& problem) {
    SCOPED_TRACE(text);
    const auto path = dir.write("t.txt", text);
    expect_input_error([&] { io::read_tum_trajectory(path); }, path, problem);
  };
  bad("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1 9\n", "line 2: expected timestamp tx ty tz qx qy qz qw (8 fields), found 9");
  bad("1 0 0 0 0 0 0 inf\n", "line 1: 'inf' is not finite");
  bad("1 0 0 0 0.5 0.5 0.5 0.5\n\n1 0 0 0 1 1 0 0\n", "line 3: quaternion has norm 1.41");
  expect_input_error([&] { io::read_tum_trajectory(dir.path() / "none.txt"); }, dir.path() / "none.txt", "not found");
  EXPECT_TRUE(io::read_tum_trajectory(dir.write("empty.txt", "# nothing\n")).empty());
}

// ---------------------------------------------------------------------------------------------
// Reading ahead

TEST(FrameReadAhead, HandsOutTheRangeInOrderAsLoadReadsIt) {
  TempDir dir;
  write_frame_folder(dir, {0, 1, 2, 3, 4});
  const io::FrameFolder folder(dir.path());
  io::FrameReadAhead reader(folder, 1, 4);
  for (std::size_t i = 1; i < 4; ++i) {
    const io::RgbdFrame f = reader.next();
    const io::RgbdFrame expected = folder.load(i);
    EXPECT_EQ(f.id, expected.id);
    EXPECT_EQ(f.timestamp, expected.timestamp);
    EXPECT_EQ(f.depth.at(0, 0), expected.depth.at(0, 0));  // each frame's depth differs (write_frame_folder)
    EXPECT_EQ(f.rgba.at(3, 2), expected.rgba.at(3, 2));
  }
  EXPECT_THROW(reader.next(), std::out_of_range);
}

TEST(FrameReadAhead, ABadFrameIsItsInputErrorWhenItsTurnComes) {
  TempDir dir;
  write_frame_folder(dir, {0, 1, 2});
  dir.write("frame-000002.color.png", "not a png");
  const io::FrameFolder folder(dir.path());
  io::FrameReadAhead reader(folder, 0, 3);
  EXPECT_EQ(reader.next().id, "000000");
  EXPECT_EQ(reader.next().id, "000001");  // frame 2 is being read meanwhile
  expect_input_error([&] { reader.next(); }, dir.path() / "frame-000002.color.png", "");
}

TEST(FrameReadAhead, GoesOutOfScopeWithAReadInFlight) {
  TempDir dir;
  write_frame_folder(dir, {0, 1});
  const io::FrameFolder folder(dir.path());
  io::FrameReadAhead reader(folder, 0, 2);
  EXPECT_EQ(reader.next().id, "000000");
}

}  // namespace
}  // namespace slamm
