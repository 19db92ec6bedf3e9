// SceneSlam's modes for the whole loop: with Fusion::off a frame is tracked and S_0 stays as it
// was; view_frame ray casts S_0 at a given pose without E or F, and casts again only when the
// pose changes; heal_frame makes S_0 take what changed in one frame and leaves the robot out.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "host/io/rgbd_dataset.h"
#include "host/slam/scene_slam.h"
#include "host/slam/volume_fit.h"
#include "tests/support/gpu_test.h"
#include "tests/support/synthetic_sequence.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

class SceneSlamGpu : public test::GpuTest {
 protected:
  void SetUp() override {
    test::GpuTest::SetUp();
    sequence = test::write_synthetic_sequence(dir.path(), 6);
    dataset = io::open_dataset(dir.path(), io::DatasetFormat::Auto, std::nullopt);
  }
  SceneSlam make_slam() {
    const auto first = dataset->load(0);
    SceneSlamConfig config;
    config.volume = fit_volume(first.depth, sequence.intrinsics, sequence.world_from_camera[0], config.preprocess,
                               {.resolution = 128});
    return SceneSlam(context(), sequence.intrinsics, config, sequence.world_from_camera[0]);
  }
  test::TempDir dir;
  test::SyntheticSequence sequence;
  std::unique_ptr<io::RgbdDataset> dataset;
};

bool same_grid(const TsdfGrid& a, const TsdfGrid& b) {
  return a.tsdf == b.tsdf && a.weight == b.weight && a.rgba == b.rgba;
}

TEST_F(SceneSlamGpu, WithoutFusionTracksAndLeavesTheModelAsItWas) {
  SceneSlam slam = make_slam();
  for (std::size_t i = 0; i < 4; ++i) {
    const auto f = dataset->load(i);
    slam.process_frame(f.depth, f.rgba);
  }
  const TsdfGrid before = slam.volume().download(context());
  const auto f = dataset->load(4);
  const FrameReport r = slam.process_frame(f.depth, f.rgba, {.fusion = Fusion::off});
  ASSERT_TRUE(r.tracked) << r.failure;
  EXPECT_EQ(r.integrate_ms, 0.0);
  EXPECT_GT(r.raycast_ms, 0.0);
  // Tracked, not lost: a 128^3 volume's coarse voxels (about 1 cm) allow a few millimetres;
  // E's accuracy is IcpGpu's and FuseCli's business.
  const Pose error = sequence.world_from_camera[4].inverse() * r.world_from_camera;
  EXPECT_LT(error.translation().norm(), 5e-3);
  EXPECT_TRUE(same_grid(before, slam.volume().download(context())));
}

TEST_F(SceneSlamGpu, ViewFrameCastsAtTheGivenPoseOnlyWhenItChanges) {
  SceneSlam slam = make_slam();
  for (std::size_t i = 0; i < 3; ++i) {
    const auto f = dataset->load(i);
    slam.process_frame(f.depth, f.rgba);
  }
  const TsdfGrid before = slam.volume().download(context());
  const auto f = dataset->load(5);
  const FrameReport first = slam.view_frame(f.depth, f.rgba, sequence.world_from_camera[5]);
  EXPECT_GT(first.raycast_ms, 0.0);
  EXPECT_EQ(first.track_ms, 0.0);
  EXPECT_TRUE(slam.pose().isApprox(sequence.world_from_camera[5]));
  const auto cast = read_back(context(), slam.virtual_view()).depth;
  // The model seen from frame 5's pose (frames 0-2 fused) looks like frame 5 where both have depth.
  const auto live = dataset->load(5);
  std::size_t compared = 0, close = 0;
  for (std::size_t i = 0; i < cast.pixels.size(); ++i) {
    const double z = live.depth.pixels[i] * 0.001;
    if (cast.pixels[i] <= 0 || z <= 0) continue;
    ++compared;
    close += std::abs(double{cast.pixels[i]} - z) < 0.01;
  }
  EXPECT_GT(compared, cast.pixels.size() / 2);
  EXPECT_GT(close, compared * 95 / 100);

  const FrameReport again = slam.view_frame(f.depth, f.rgba, sequence.world_from_camera[5]);
  EXPECT_EQ(again.raycast_ms, 0.0) << "same pose: no new cast";
  const FrameReport moved = slam.view_frame(f.depth, f.rgba, sequence.world_from_camera[4]);
  EXPECT_GT(moved.raycast_ms, 0.0);
  EXPECT_TRUE(same_grid(before, slam.volume().download(context())));
}

// S_0 after an object left its place: five frames fused, then one frame in which a block of the
// image sees 25 cm further (the surface behind where the object stood), and another block 25 cm
// nearer (the robot's arm, masked out). Healed (changed pixels marked 2), the ray cast shows the
// far surface where the object was; fused the usual way (marked 1) one frame cannot outweigh
// five and the ghost stays. The arm's block is not fused either way.
TEST_F(SceneSlamGpu, HealFrameTakesWhatChangedInOneFrameAndLeavesTheMaskedRobotOut) {
  const auto live = dataset->load(5);
  const int w = live.depth.width, h = live.depth.height;
  const auto in_left = [&](int x, int y) { return x >= w / 8 && x < 3 * w / 8 && y >= h / 4 && y < 3 * h / 4; };
  const auto in_right = [&](int x, int y) { return x >= 5 * w / 8 && x < 7 * w / 8 && y >= h / 4 && y < 3 * h / 4; };
  Image<std::uint16_t> changed = live.depth;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint16_t& d = changed.at(x, y);
      if (d == 0) continue;
      if (in_left(x, y)) d = static_cast<std::uint16_t>(d + 250);
      if (in_right(x, y)) d = static_cast<std::uint16_t>(d - 250);
    }
  }
  struct Share {
    double left_new = 0, right_old = 0, elsewhere_same = 0;
  };
  const auto heal_with = [&](std::uint32_t changed_mark) {
    SceneSlam slam = make_slam();
    for (std::size_t i = 0; i < 5; ++i) {
      const auto f = dataset->load(i);
      slam.process_frame(f.depth, f.rgba, {.known_pose = &sequence.world_from_camera[i]});
    }
    Image<std::uint32_t> mask(w, h);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) mask.at(x, y) = in_left(x, y) ? changed_mark : in_right(x, y) ? 0u : 1u;
    }
    const FrameReport r = slam.heal_frame(changed, live.rgba, sequence.world_from_camera[5], mask);
    EXPECT_GT(r.integrate_ms, 0.0);
    const auto cast = read_back(context(), slam.virtual_view()).depth;
    std::size_t left = 0, right = 0, rest = 0;
    Share share;
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const double c = cast.at(x, y), before = live.depth.at(x, y) * 1e-3, now = changed.at(x, y) * 1e-3;
        if (c <= 0 || before <= 0) continue;
        constexpr double kClose = 0.015;  // 1.5 voxels of the 128^3 volume
        if (in_left(x, y)) ++left, share.left_new += std::abs(c - now) < kClose;
        else if (in_right(x, y)) ++right, share.right_old += std::abs(c - before) < kClose;
        else ++rest, share.elsewhere_same += std::abs(c - before) < kClose;
      }
    }
    EXPECT_GT(left, 100u);
    EXPECT_GT(right, 100u);
    share.left_new /= static_cast<double>(std::max<std::size_t>(left, 1));
    share.right_old /= static_cast<double>(std::max<std::size_t>(right, 1));
    share.elsewhere_same /= static_cast<double>(std::max<std::size_t>(rest, 1));
    std::printf("[ heal     ] changed pixels marked %u: %.3f of them show the far surface; %.3f of the robot's show "
                "the old one; %.3f elsewhere unchanged\n",
                changed_mark, share.left_new, share.right_old, share.elsewhere_same);
    return share;
  };
  const Share healed = heal_with(2u);
  EXPECT_GT(healed.left_new, 0.95);
  EXPECT_GT(healed.right_old, 0.95);
  EXPECT_GT(healed.elsewhere_same, 0.95);
  const Share fused = heal_with(1u);
  EXPECT_LT(fused.left_new, 0.2) << "one ordinary frame against five should leave the ghost";
  EXPECT_GT(fused.right_old, 0.95);
}

// A camera that moves faster than E's basin from the last pose (8 cm and 6 degrees a frame),
// with a prediction of each frame's pose as the robot's head kinematics give it (here the
// truth, off by 2 cm and 1 degree): E starts from the prediction and corrects its error.
TEST_F(SceneSlamGpu, TrackingStartsFromTheGuessAndCorrectsItsError) {
  test::TempDir fast_dir;
  const test::SyntheticSequence fast = test::write_synthetic_sequence(fast_dir.path(), 4, 0.08, 6.0);
  const auto frames = io::open_dataset(fast_dir.path(), io::DatasetFormat::Auto, std::nullopt);
  const auto track = [&](bool guessed) {
    SceneSlamConfig config;
    config.volume = fit_volume(frames->load(0).depth, fast.intrinsics, fast.world_from_camera[0], config.preprocess,
                               {.resolution = 128});
    SceneSlam slam(context(), fast.intrinsics, config, fast.world_from_camera[0]);
    double worst = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      const auto f = frames->load(i);
      FrameHints hints;
      if (guessed && i > 0) {
        hints.guess = fast.world_from_camera[i] * Eigen::Translation3d(0.02, 0.0, 0.0) *
                      Eigen::AngleAxisd(std::numbers::pi / 180, Eigen::Vector3d::UnitY());
      }
      const FrameReport r = slam.process_frame(f.depth, f.rgba, hints);
      if (i > 0 && !r.tracked) return 1.0;  // lost
      worst = std::max(worst, (fast.world_from_camera[i].inverse() * r.world_from_camera).translation().norm());
    }
    return worst;
  };
  const double with_guess = track(true), without = track(false);
  std::printf("[ measure  ] worst camera error: %.1f mm from the guess, %.1f mm from the last pose (1000 = lost)\n",
              with_guess * 1e3, without * 1e3);
  EXPECT_LT(with_guess, 5e-3) << "the guess is 20 mm off: E corrected it";
  EXPECT_GT(without, 10e-3) << "the motion is within reach from the last pose: the test shows nothing";
}

}  // namespace
}  // namespace slamm
