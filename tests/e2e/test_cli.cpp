// The `slamm` program end to end: what a user runs and sees, including every bad input the
// foundation handles (one line on stderr naming the file, non-zero exit, never a crash).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>

#include "tests/support/cli.h"
#include "tests/support/data.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

using test::expect_one_line_error;
using test::run_slamm;
using test::TempDir;


// A tiny valid frame-folder data set that each bad-input test then breaks in one way.
struct TinyDataSet {
  TempDir dir;
  TinyDataSet() {
    dir.write("camera-intrinsics.txt", "50 0 16 0 50 12 0 0 1\n");
    cv::imwrite(depth().string(), cv::Mat(24, 32, CV_16UC1, cv::Scalar(1200)));
    cv::imwrite(colour().string(), cv::Mat(24, 32, CV_8UC3, cv::Scalar(40, 80, 120)));
  }
  std::filesystem::path depth() const { return dir.path() / "frame-000000.depth.png"; }
  std::filesystem::path colour() const { return dir.path() / "frame-000000.color.png"; }
  std::string args(const std::filesystem::path& out) const {
    return "preprocess --dataset '" + dir.path().string() + "' --out '" + out.string() + "'";
  }
};

TEST(Cli, DevicesListsLavapipeWithItsLimits) {
  const auto r = run_slamm("devices");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("llvmpipe"), std::string::npos) << r.out;
  for (const char* field : {"api version", "maxStorageBufferRange", "max workgroup count", "max workgroup size",
                            "subgroup size", "memory heap 0"}) {
    EXPECT_NE(r.out.find(field), std::string::npos) << field;
  }
}

TEST(Cli, NoVulkanDriverSaysHowToInstallOne) {
  const auto r = run_slamm("devices", "VK_DRIVER_FILES=/nonexistent/icd.json VK_ICD_FILENAMES=/nonexistent/icd.json");
  expect_one_line_error(r, "mesa-vulkan-drivers");
}

TEST(Cli, UnknownDeviceSelectorListsTheDevices) {
  TinyDataSet data;
  const TempDir out;
  const auto r = run_slamm(data.args(out.path()), "SLAMM_DEVICE=no-such-gpu");
  expect_one_line_error(r, "SLAMM_DEVICE=no-such-gpu");
  EXPECT_NE(r.err.find("llvmpipe"), std::string::npos) << r.err;
}

TEST(Cli, PreprocessWritesPreviewsOfEveryLevel) {
  TinyDataSet data;
  const TempDir out;
  const auto r = run_slamm(data.args(out.path()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  for (int level = 0; level < 3; ++level) {
    for (const char* what : {"depth", "normal", "intensity"}) {
      const auto png = out.path() / ("000000_" + std::string(what) + "_L" + std::to_string(level) + ".png");
      const cv::Mat image = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
      ASSERT_FALSE(image.empty()) << png;
      EXPECT_EQ(image.cols, 32 >> level) << png;
    }
  }
  for (const auto& e : std::filesystem::directory_iterator(out.path())) {
    EXPECT_EQ(e.path().string().find("partial"), std::string::npos) << "left behind: " << e.path();
  }
}

TEST(Cli, PreprocessOnTheRealDataSet) {
  SLAMM_REQUIRE_REDKITCHEN(dir);
  const TempDir out;
  const auto r = run_slamm("preprocess --dataset '" + dir.string() + "' --out '" + out.path().string() + "' --first 10");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("frame 000160 level 0: 640x480"), std::string::npos) << r.out;
  const cv::Mat normals = cv::imread((out.path() / "000160_normal_L0.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(normals.cols, 640);
  // Most of a kitchen counter seen by a Kinect has normals (non-black pixels).
  EXPECT_GT(cv::countNonZero(normals), 640 * 480 * 7 / 10);
}

TEST(Cli, MissingIntrinsicsIsNamed) {
  TinyDataSet data;
  std::filesystem::remove(data.dir.path() / "camera-intrinsics.txt");
  const TempDir out;
  expect_one_line_error(run_slamm(data.args(out.path())), "camera-intrinsics.txt: file not found");
}

TEST(Cli, CorruptPngIsNamed) {
  TinyDataSet data;
  data.dir.write("frame-000000.color.png", "\x89PNG\r\n\x1a\ngarbage");
  const TempDir out;
  expect_one_line_error(run_slamm(data.args(out.path())), "frame-000000.color.png: unreadable or corrupt image");
}

TEST(Cli, EightBitDepthIsNamed) {
  TinyDataSet data;
  cv::imwrite(data.depth().string(), cv::Mat(24, 32, CV_8UC1, cv::Scalar(9)));
  const TempDir out;
  expect_one_line_error(run_slamm(data.args(out.path())), "frame-000000.depth.png: depth must be a 16-bit");
}

TEST(Cli, WrongSizedColourIsNamed) {
  TinyDataSet data;
  cv::imwrite(data.colour().string(), cv::Mat(20, 32, CV_8UC3));
  const TempDir out;
  expect_one_line_error(run_slamm(data.args(out.path())), "frame-000000.color.png: image is 32x20");
}

TEST(Cli, DepthAllZeroIsNamed) {
  TinyDataSet data;
  cv::imwrite(data.depth().string(), cv::Mat(24, 32, CV_16UC1, cv::Scalar(0)));
  const TempDir out;
  expect_one_line_error(run_slamm(data.args(out.path())), "depth is all zero");
}

TEST(Cli, EmptyFolderIsNamed) {
  const TempDir empty, out;
  expect_one_line_error(run_slamm("preprocess --dataset '" + empty.path().string() + "' --out '" +
                                  out.path().string() + "'"),
                        "no frame-NNNNNN.depth.png");
}

TEST(Cli, BenchRefusesTooFewRuns) {
  const auto r = run_slamm("bench --runs 5");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.status, -1);
}

TEST(Cli, RunRejectsBadFrameCounts) {
  const TempDir out;
  expect_one_line_error(run_slamm("run --out '" + out.path().string() + "' --explore-frames 1"), "--explore-frames");
  expect_one_line_error(run_slamm("run --out '" + out.path().string() + "' --explore-frames 20 --discovery-frames 30"),
                        "--discovery-frames");
}

TEST(Cli, ARecordedRunNeedsFramesToWatchAfterItsExploration) {
  SLAMM_REQUIRE_REDKITCHEN(redkitchen);
  const TempDir out;
  const std::string dataset = redkitchen.string();
  expect_one_line_error(run_slamm("run --out '" + out.path().string() + "' --dataset '" + dataset + "'"),
                        "has 50 frames: --explore-frames 60 needs at least 62");
  expect_one_line_error(
      run_slamm("run --out '" + out.path().string() + "' --dataset '" + dataset + "' --scene assets/scenes/workbench.json"),
      "--scene");
  expect_one_line_error(run_slamm("run --out '" + out.path().string() + "' --dataset '" + dataset + "' --bag x.bag"),
                        "--bag");
  expect_one_line_error(run_slamm("run --out '" + out.path().string() + "' --dataset '" + dataset + "' --grasp"),
                        "--grasp: a recorded run has no robot");
}

// `slamm run --ros`'s bad inputs; the live run itself is tests/ros/test_run_ros.cpp.
TEST(Cli, ALiveRunOverRosRefusesWhatDoesNotGoWithIt) {
  const TempDir out;
  const std::string o = " --out '" + out.path().string() + "'";
  expect_one_line_error(run_slamm("run --watchdog 2" + o), "--watchdog: goes with --ros");
#if SLAMM_WITH_ROS
  expect_one_line_error(run_slamm("run --ros --dataset /tmp" + o), "--ros: a live run reads no recording");
  // No master: one line naming where it looked.
  expect_one_line_error(run_slamm("run --ros" + o, "ROS_MASTER_URI=http://127.0.0.1:9"),
                        "no ROS master answers at http://127.0.0.1:9");
#else
  expect_one_line_error(run_slamm("run --ros" + o), "built without ROS");
#endif
}

}  // namespace
}  // namespace slamm
