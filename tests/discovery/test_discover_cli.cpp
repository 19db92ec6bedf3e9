// `slamm discover` end to end on a short simulated explore: Felzenszwalb-Huttenlocher writes
// candidates, metrics against the simulator's masks, segment pictures and the precision/recall
// plot; bad inputs are one-line errors.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "host/discovery/segment_video.h"
#include "tests/support/cli.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

using test::expect_one_line_error;
using test::read_json;
using test::run_slamm;

constexpr int kFrames = 4;

// One simulated data set for the whole suite: rendering it is the slow part.
class DiscoverCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = std::make_unique<test::TempDir>();
    const auto r = run_slamm("sim --out '" + data_->path().string() + "' --frames " + std::to_string(kFrames) +
                             " --script explore");
    ASSERT_EQ(r.status, 0) << r.out << r.err;
  }
  static void TearDownTestSuite() { data_.reset(); }
  // Built by appends: GCC 12 at -O3 reports a false -Wrestrict for "'" + std::string&& (CI
  // builds -Werror).
  static std::string dataset() {
    std::string quoted = "'";
    quoted += data_->path().string();
    quoted += "'";
    return quoted;
  }

  static inline std::unique_ptr<test::TempDir> data_;
};

TEST_F(DiscoverCli, FhWritesCandidatesMetricsAndOverlays) {
  const test::TempDir out;
  const auto r = run_slamm("discover --dataset " + dataset() + " --out '" + out.path().string() +
                           "' --method fh --frames " + std::to_string(kFrames) + " --overlays 2");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("fh: "), std::string::npos) << r.out;

  const auto candidates = read_json(out.path() / "candidates.json");
  EXPECT_EQ(candidates["poses"], "ground_truth");
  EXPECT_GT(candidates["support_plane"]["inlier_fraction"].get<double>(), 0.2);
  const auto& list = candidates["methods"]["fh"]["candidates"];
  ASSERT_GT(list.size(), 0u);
  for (const auto& c : list) {
    for (const char* key : {"id", "frames", "centroid_world", "extents_m", "axes_world", "pixel_count", "height_m"})
      EXPECT_TRUE(c.contains(key)) << key;
    EXPECT_EQ(c["centroid_world"].size(), 3u);
    EXPECT_EQ(c["extents_m"].size(), 3u);
    ASSERT_EQ(c["frames"].size(), 1u) << "a per-frame method's candidate lives in one frame";
    for (const auto& [frame, contours] : c["frames"].items()) {
      EXPECT_EQ(frame.size(), 6u) << "the data set's frame id";
      ASSERT_GT(contours.size(), 0u);
      for (const auto& p : contours[0]) {
        EXPECT_GE(p[0].get<int>(), 0);
        EXPECT_LT(p[0].get<int>(), 640);
        EXPECT_GE(p[1].get<int>(), 0);
        EXPECT_LT(p[1].get<int>(), 480);
      }
    }
  }

  const auto metrics = read_json(out.path() / "metrics.json");
  EXPECT_TRUE(metrics["ground_truth"].get<bool>());
  const auto& fh = metrics["methods"]["fh"];
  ASSERT_EQ(fh["pr"]["precision"].size(), static_cast<std::size_t>(kFrames));
  for (const char* key : {"precision", "recall", "f1"})
    for (const auto& v : fh["pr"][key]) {
      EXPECT_GE(v.get<double>(), 0.0) << key;
      EXPECT_LE(v.get<double>(), 1.0) << key;
    }
  // Loose on purpose: this checks that candidates land on the objects, not FH's quality.
  EXPECT_GT(fh["pr"]["recall_mean"].get<double>(), 0.3);
  EXPECT_GT(fh["pr"]["precision_mean"].get<double>(), 0.3);
  EXPECT_GE(fh["undersegmentation_error"].get<double>(), 0.0);
  EXPECT_GT(fh["boundary_recall_2d"].get<double>(), 0.3);
  EXPECT_LE(fh["boundary_recall"].get<double>(), 1.0);
  EXPECT_GT(fh["ms"]["segment"].get<double>(), 0.0);
  const auto pr = read_json(out.path() / "pr.json");
  const auto& fh_pr = pr["methods"]["fh"];
  ASSERT_EQ(fh_pr["precision"].size(), static_cast<std::size_t>(kFrames));
  ASSERT_EQ(fh_pr["recall"].size(), static_cast<std::size_t>(kFrames));
  for (const char* key : {"precision_mean", "recall_mean", "f1_mean"}) EXPECT_TRUE(fh_pr.contains(key)) << key;
  EXPECT_GT(fh_pr["seconds"]["segment"].get<double>(), 0.0);
  EXPECT_GT(fh_pr["seconds"]["total"].get<double>(), 0.0);

  const cv::Mat plot = cv::imread((out.path() / "pr.png").string());
  ASSERT_FALSE(plot.empty()) << "pr.png";
  EXPECT_GT(plot.cols, 400);
  EXPECT_FALSE(std::filesystem::exists(out.path() / "segments" / "fh_000001.png")) << "--overlays 2: two frames";
  for (const char* name : {"fh_000000.png", "fh_000003.png"}) {
    const cv::Mat overlay = cv::imread((out.path() / "segments" / name).string());
    ASSERT_FALSE(overlay.empty()) << name;
    EXPECT_EQ(overlay.cols, 640);
    EXPECT_EQ(overlay.rows, 480);
  }
}

TEST_F(DiscoverCli, BadInputsAreOneLineErrors) {
  const test::TempDir out;
  const std::string to = " --out '" + out.path().string() + "'";
  const std::string missing = (out.path() / "no_such_folder").string();
  expect_one_line_error(run_slamm("discover --dataset '" + missing + "'" + to), missing);
  expect_one_line_error(run_slamm("discover --dataset " + dataset() + to + " --method nope"), "--method nope");
  expect_one_line_error(run_slamm("discover --dataset " + dataset() + to + " --frames 5"), "--frames 5");
  expect_one_line_error(run_slamm("discover --dataset " + dataset() + to + " --frames 2 --first 1 --stride 3"),
                        "--stride 3");
  expect_one_line_error(run_slamm("discover --dataset " + dataset() + to + " --stride 0"), "--stride");
  expect_one_line_error(run_slamm("discover --dataset " + dataset() + to + " --frames 1"), "--frames must be at least 2");
}

// A copy of the first `frames` frames of the simulated data set (colour, depth, pose), without masks.
void copy_frames(const std::filesystem::path& from, const std::filesystem::path& to, int frames) {
  namespace fs = std::filesystem;
  for (const char* f : {"camera-intrinsics.txt", "frame-rate.txt"})
    if (fs::exists(from / f)) fs::copy_file(from / f, to / f);
  for (int i = 0; i < frames; ++i) {
    char id[32];
    std::snprintf(id, sizeof id, "frame-%06d", i);
    for (const char* ext : {".color.png", ".depth.png", ".pose.txt"})
      fs::copy_file(from / (std::string(id) + ext), to / (std::string(id) + ext));
  }
}

TEST_F(DiscoverCli, ADataSetOfOneFrameIsAOneLineError) {
  const test::TempDir one, out;
  copy_frames(data_->path(), one.path(), 1);
  expect_one_line_error(run_slamm("discover --dataset '" + one.path().string() + "' --out '" + out.path().string() +
                                  "' --frames 1"),
                        "discovery needs at least 2");
}

TEST_F(DiscoverCli, FramesWithoutDepthAreAOneLineError) {
  const test::TempDir no_depth, out;
  copy_frames(data_->path(), no_depth.path(), 2);
  const cv::Mat zeros(480, 640, CV_16UC1, cv::Scalar(0));
  ASSERT_TRUE(cv::imwrite((no_depth.path() / "frame-000001.depth.png").string(), zeros));
  expect_one_line_error(run_slamm("discover --dataset '" + no_depth.path().string() + "' --out '" +
                                  out.path().string() + "' --frames 2 --method fh"),
                        "depth is all zero");
}

}  // namespace
}  // namespace slamm
