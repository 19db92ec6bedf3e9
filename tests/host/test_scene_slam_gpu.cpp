// SceneSlam's modes for the whole loop: with Fusion::off a frame is tracked and S_0 stays as it
// was; view_frame ray casts S_0 at a given pose without E or F, and casts again only when the
// pose changes.
#include <gtest/gtest.h>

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
  const FrameReport r = slam.process_frame(f.depth, f.rgba, nullptr, Fusion::off);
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

}  // namespace
}  // namespace slamm
