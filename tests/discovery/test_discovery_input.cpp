// Loading discovery's input from a frame folder: the frame range, metres and BGR, the poses, and
// the simulator's ground-truth masks; bad ranges and broken mask sets are errors naming the flag
// or the file.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <fmt/format.h>

#include <fstream>

#include "host/io/frame_folder.h"
#include "host/pipeline/discovery_input.h"
#include "tests/support/expect_input_error.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

constexpr int kW = 16, kH = 12;

// Frame i: depth (1000 + i) mm everywhere, colour R = 10 i, G = 100, B = 200, mask id i on the
// left half, pose translated by i along x.
void write_folder(const test::TempDir& dir, int frames, bool poses, bool masks) {
  dir.write("camera-intrinsics.txt", "20 0 7.5\n0 20 5.5\n0 0 1\n");
  for (int i = 0; i < frames; ++i) {
    const std::string stem = (dir.path() / fmt::format("frame-{:06d}", i)).string();
    cv::imwrite(stem + ".depth.png", cv::Mat_<std::uint16_t>(kH, kW, static_cast<std::uint16_t>(1000 + i)));
    cv::imwrite(stem + ".color.png", cv::Mat3b(kH, kW, cv::Vec3b(200, 100, static_cast<std::uint8_t>(10 * i))));
    if (poses) std::ofstream(stem + ".pose.txt") << fmt::format("1 0 0 {}\n0 1 0 0\n0 0 1 0\n0 0 0 1\n", i);
    if (masks) {
      cv::Mat_<std::uint16_t> m(kH, kW, std::uint16_t{0});
      m(cv::Rect(0, 0, kW / 2, kH)) = static_cast<std::uint16_t>(i);
      cv::imwrite(stem + ".mask.png", m);
    }
  }
}

TEST(DiscoveryInput, TakesEveryStrideThFrameFromFirstWithPosesAndMasks) {
  const test::TempDir dir;
  write_folder(dir, 6, true, true);
  const io::FrameFolder folder(dir.path());
  const DiscoveryInput in = load_discovery_input(folder, {1, 3, 2});
  ASSERT_EQ(in.video.frames.size(), 3u);
  EXPECT_EQ(in.frame_ids, (std::vector<std::string>{"000001", "000003", "000005"}));
  EXPECT_EQ(in.video.K.width, kW);
  EXPECT_FLOAT_EQ(in.video.K.fx, 20.0f);
  EXPECT_TRUE(in.ground_truth_poses);
  ASSERT_TRUE(in.truth);
  ASSERT_EQ(in.truth->size(), 3u);
  for (std::size_t j = 0; j < 3; ++j) {
    const int i = 1 + 2 * static_cast<int>(j);
    const auto& f = in.video.frames[j];
    EXPECT_FLOAT_EQ(f.depth(3, 4), static_cast<float>((1000 + i) * 0.001));
    EXPECT_EQ(f.bgr(3, 4), cv::Vec3b(200, 100, static_cast<std::uint8_t>(10 * i))) << "B, G, R as OpenCV orders them";
    EXPECT_DOUBLE_EQ(f.T_wc.translation().x(), i);
    EXPECT_EQ((*in.truth)[j](2, 2), i);
    EXPECT_EQ((*in.truth)[j](2, kW - 1), 0);
  }
}

TEST(DiscoveryInput, IdentityPosesAndNoTruthWithoutThem) {
  const test::TempDir dir;
  write_folder(dir, 3, false, false);
  const DiscoveryInput in = load_discovery_input(io::FrameFolder(dir.path()), {0, 3, 1});
  EXPECT_FALSE(in.ground_truth_poses);
  EXPECT_FALSE(in.truth);
  for (const auto& f : in.video.frames) EXPECT_TRUE(f.T_wc.isApprox(Pose::Identity()));
}

TEST(DiscoveryInput, RangesPastTheEndOrEmptyAreErrorsNamingTheFlags) {
  const test::TempDir dir;
  write_folder(dir, 4, true, false);
  const io::FrameFolder folder(dir.path());
  test::expect_input_error([&] { load_discovery_input(folder, {0, 5, 1}); }, dir.path(),
                           "--frames 5 --first 0 --stride 1 needs frame index 4, but the data set has 4 frames");
  test::expect_input_error([&] { load_discovery_input(folder, {2, 2, 2}); }, dir.path(), "needs frame index 4");
  test::expect_input_error([&] { load_discovery_input(folder, {0, 0, 1}); }, dir.path(), "--frames must be at least 2");
  test::expect_input_error([&] { load_discovery_input(folder, {0, 2, 0}); }, dir.path(), "--stride must be at least 1");
}

TEST(DiscoveryInput, AMissingMaskAmongMasksIsAnErrorNamingIt) {
  const test::TempDir dir;
  write_folder(dir, 3, true, true);
  std::filesystem::remove(dir.path() / "frame-000002.mask.png");
  const io::FrameFolder folder(dir.path());
  test::expect_input_error([&] { load_discovery_input(folder, {0, 3, 1}); }, dir.path() / "frame-000002.mask.png",
                           "missing");
  EXPECT_NO_THROW(load_discovery_input(folder, {0, 2, 1}));
}

}  // namespace
}  // namespace slamm
