// `slamm run` on a recorded sequence (host/pipeline/recorded_run.h): the simulator records its
// demo with the robot hidden from the camera - it explores, then pokes the gray box - as a frame
// folder and, with ROS, a rosbag; the run, given only the recording, must verify the one
// candidate that moved, where the gray box stood, and reject the others.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/support/cli.h"
#include "tests/support/pose_file.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

namespace fs = std::filesystem;
using test::read_json;
using test::run_slamm;

TEST(RunRecorded, TheCandidateThatMovedIsVerifiedAndTheOthersRejected) {
  const test::TempDir dir;
  const fs::path folder = dir.path() / "demo", bag = dir.path() / "demo.bag", out = dir.path() / "out";
#if SLAMM_WITH_ROS
  const std::string record = " --out-bag '" + bag.string() + "'";
  const std::string input = "--bag '" + bag.string() + "'";
#else
  const std::string record;
  const std::string input = "--dataset '" + folder.string() + "'";
#endif
  const auto sim = run_slamm("sim --script demo:gray_box --hide-robot --out '" + folder.string() + "'" + record);
  ASSERT_EQ(sim.status, 0) << sim.err;
  const auto run = run_slamm("run " + input + " --out '" + out.string() + "' --explore-frames 120");
  ASSERT_EQ(run.status, 0) << run.out << run.err;

  const nlohmann::json report = read_json(out / "report.json");
  ASSERT_EQ(report["objects"].size(), 1u) << report.dump(1);
  EXPECT_GE(report["rejected"].size(), 4u) << "the other objects and the sheet";
  for (const auto& r : report["rejected"]) EXPECT_EQ(r["reason"], "no motion in its footprint while watched");
  const nlohmann::json& object = report["objects"][0];
  EXPECT_EQ(object["action"], "none (recorded)");
  EXPECT_GE(object["first_moving_frame"].get<int>(), 240) << "nothing moved while the demo explored";

  // Where the gray box stood, in the simulator's world: the recording's frame 0 is the run's
  // world when it has no ground truth (a bag), the simulator's when it has (a frame folder).
  const nlohmann::json objects = read_json(folder / "objects.json");
  Eigen::Vector3d truth = Eigen::Vector3d::Zero();
  for (const auto& o : objects["objects"]) {
    if (o["name"] != "gray_box") continue;
    const auto& p = o["poses"][0];  // x y z qw qx qy qz
    truth = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  ASSERT_GT(truth.norm(), 0) << "no gray_box in objects.json";
  const auto& c = object["box"]["centre_world"];
  Eigen::Vector3d centre(c[0], c[1], c[2]);
#if SLAMM_WITH_ROS
  centre = test::read_pose_matrix(folder / "frame-000000.pose.txt") * centre;
#endif
  EXPECT_LT((centre.head<2>() - truth.head<2>()).norm(), 0.05) << "the verified box is not where the gray box was";

  EXPECT_TRUE(fs::exists(out / "scene.glb"));
  EXPECT_TRUE(fs::exists(out / "trajectory.txt"));
  EXPECT_TRUE(fs::exists(out / "verification.json"));
  EXPECT_EQ(read_json(out / "metrics.json")["tracking_failures"], 0);
}

}  // namespace
}  // namespace slamm
