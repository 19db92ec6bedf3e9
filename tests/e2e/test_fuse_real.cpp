// `slamm fuse` on the real 7-Scenes redkitchen frames (issue 3's bar), with its defaults and
// with E iterating and casting its reference at level 1 only: no tracking failure, and an ATE
// at least three times better than Open3D 0.16's tensor SLAM (0.043 m on this machine,
// tests/peers/open3d_redkitchen.py), which is also within 0.015 m.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/cli.h"
#include "tests/support/data.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

void expect_within_bar(const std::string& options) {
  SLAMM_REQUIRE_REDKITCHEN(dataset);
  const test::TempDir out;
  const auto r =
      test::run_slamm("fuse --dataset '" + dataset.string() + "' --out '" + out.path().string() + "'" + options);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto metrics = test::read_json(out.path() / "metrics.json");
  EXPECT_EQ(metrics["frames"], 50);
  EXPECT_EQ(metrics["tracking_failures"], 0) << metrics.dump(2);
  EXPECT_LE(metrics["ate_rmse_m"].get<double>(), 0.043 / 3) << metrics.dump(2);
  // The full-resolution figures, also where E's reference is cast coarser.
  const cv::Mat figure = cv::imread((out.path() / "raycast" / "000040.png").string(), cv::IMREAD_GRAYSCALE);
  ASSERT_EQ(figure.cols, 640);
  EXPECT_GT(cv::countNonZero(figure), 640 * 480 / 2) << "the ray cast should see most of the kitchen";
}

TEST(FuseReal, TracksTheRedkitchenWithoutFailureWithinItsBar) { expect_within_bar(""); }

// E without level 0, its reference cast at level 1, a quarter of the rays (SceneSlamConfig).
TEST(FuseReal, WithoutLevelZeroAndItsCastTracksTheRedkitchenWithinTheSameBar) {
  expect_within_bar(" --icp-iterations 0,20,10 --reference-level 1");
}

}  // namespace
}  // namespace slamm
