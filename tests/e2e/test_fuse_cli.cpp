// `slamm fuse` end to end: on a synthetic sequence with exact ground truth (tracking must hold
// and the trajectory match), its outputs (trajectory, glTF that passes the Khronos validator,
// PLY, metrics.json, ray-cast PNGs), and its bad-input errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <fstream>

#include "tests/support/cli.h"
#include "tests/support/synthetic_sequence.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

using test::expect_one_line_error;
using test::read_json;
using test::run_slamm;
using test::TempDir;



TEST(FuseCli, TracksASyntheticSequenceAndWritesEveryOutput) {
  const TempDir data, out;
  // 40 frames: tracking used to run away ~25 frames in (rotation rounding growing threefold per
  // frame, see orthonormalized() in host/core/pose.h), so 20 frames could not show it.
  test::write_synthetic_sequence(data.path(), 40);
  const auto r = run_slamm("fuse --dataset '" + data.path().string() + "' --out '" + out.path().string() +
                           "' --resolution 128 --volume-size 2.4");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("frame 40/40"), std::string::npos) << r.out;
  const auto metrics = read_json(out.path() / "metrics.json");
  EXPECT_EQ(metrics["frames"], 40);
  EXPECT_EQ(metrics["tracking_failures"], 0);
  // Exact depth and a 1.9 cm voxel grid: the trajectory stays within a few millimetres.
  EXPECT_LT(metrics["ate_rmse_m"].get<double>(), 0.005) << metrics.dump(2);
  EXPECT_LT(metrics["rpe_rot_rmse_deg"].get<double>(), 0.2) << metrics.dump(2);
  for (const char* stage : {"preprocess", "track", "integrate", "raycast", "frame_total"}) {
    ASSERT_TRUE(metrics["ms"].contains(stage)) << stage;
    for (const char* stat : {"median", "mean", "max"}) EXPECT_GT(metrics["ms"][stage][stat].get<double>(), 0.0) << stage;
  }
  // trajectory.txt: one TUM line per frame.
  std::ifstream traj(out.path() / "trajectory.txt");
  int lines = 0;
  for (std::string line; std::getline(traj, line);) lines += !line.empty() && line[0] != '#';
  EXPECT_EQ(lines, 40);
  // Ray casts every 10th frame, PLY and a valid glTF.
  EXPECT_FALSE(cv::imread((out.path() / "raycast" / "000010.png").string()).empty());
  EXPECT_GT(std::filesystem::file_size(out.path() / "scene.ply"), 1000u);
  const std::string validate = std::string("'") + SLAMM_NODE + "' '" + SLAMM_VALIDATE_GLTF + "' '" +
                               (out.path() / "scene.glb").string() + "' > /dev/null";
  EXPECT_EQ(std::system(validate.c_str()), 0) << "scene.glb fails the Khronos glTF validator";
}

// `slamm fuse` of a one-frame synthetic sequence with `options` fails with a one-line error
// that holds `needle`.
void expect_fuse_of_one_frame_rejects(const std::string& options, const std::string& needle) {
  const TempDir data, out;
  test::write_synthetic_sequence(data.path(), 1);
  expect_one_line_error(
      run_slamm("fuse --dataset '" + data.path().string() + "' --out '" + out.path().string() + "' " + options), needle);
}

TEST(FuseCli, RejectsAResolutionThatIsNotAMultipleOfEight) {
  expect_fuse_of_one_frame_rejects("--resolution 100", "multiple of 8");
}

TEST(FuseCli, RejectsAVolumeTooLargeForTheDevice) {
  expect_fuse_of_one_frame_rejects("--resolution 1024", "lower --resolution");
}

TEST(FuseCli, RejectsAReferenceCastCoarserThanALevelThatIterates) {
  expect_fuse_of_one_frame_rejects("--icp-iterations 10,5,4 --reference-level 1", "coarser than ICP level 0");
}

// `slamm fuse` of a synthetic sequence of `frames` frames with `file` overwritten by `text`
// fails with a one-line error naming that file, and writes none of its outputs.
void expect_fuse_rejects_the_file(int frames, const std::string& file, const std::string& text) {
  const TempDir data, out;
  test::write_synthetic_sequence(data.path(), frames);
  std::ofstream(data.path() / file) << text;
  expect_one_line_error(run_slamm("fuse --dataset '" + data.path().string() + "' --out '" + out.path().string() + "'"),
                        file);
  EXPECT_FALSE(std::filesystem::exists(out.path() / "metrics.json"));
  EXPECT_FALSE(std::filesystem::exists(out.path() / "trajectory.txt"));
}

TEST(FuseCli, RejectsANanPose) {
  expect_fuse_rejects_the_file(2, "frame-000001.pose.txt", "1 0 0 nan\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
}

// The frame after the current one is read ahead on a thread: a frame that cannot be read is
// still a one-line error naming it, when its turn comes.
TEST(FuseCli, RejectsACorruptFrameLaterInTheSequence) {
  expect_fuse_rejects_the_file(4, "frame-000002.color.png", "not a png");
}

TEST(FuseCli, RejectsAMalformedTumList) {
  const TempDir data, out;
  std::ofstream(data.path() / "rgb.txt") << "# rgb\n1.0 rgb/1.png\n";
  std::ofstream(data.path() / "depth.txt") << "# depth\n1.0\n";
  expect_one_line_error(run_slamm("fuse --dataset '" + data.path().string() + "' --out '" + out.path().string() + "'"),
                        "depth.txt");
}

}  // namespace
}  // namespace slamm
