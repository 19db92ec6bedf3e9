// `slamm bench` as a user runs it: every GPU operator measured and printed, the JSON report
// complete. Slow (minutes under the sanitizers: it also runs the IK, simulator and discovery
// benchmarks), so it has a program of its own with the `slow` label.
#include <gtest/gtest.h>

#include <vector>

#include <nlohmann/json.hpp>

#include <fstream>

#include "tests/support/cli.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

using test::run_slamm;
using test::TempDir;

TEST(BenchCli, ReportsEveryOperator) {
  const TempDir out;
  const auto json_path = out.path() / "bench.json";
  const auto r = run_slamm("bench --runs 20 --warmup 1 --resolutions 64 --json '" + json_path.string() + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(json_path);
  const auto report = nlohmann::json::parse(in);
  EXPECT_EQ(report["runs"], 20);
  EXPECT_EQ(report["width"], 640);
  for (const char* op : {"depth_to_metres", "bilateral", "intensity", "pyramid_down", "vertex_map", "normal_map",
                         "preprocess_total", "integrate_cull_64", "integrate_64", "raycast_64", "raycast_64_every_brick",
                         "raycast_64_3_levels", "track_iteration_L0_64"}) {
    ASSERT_TRUE(report["operators"].contains(op)) << op;
    const auto& s = report["operators"][op];
    EXPECT_EQ(s["count"], 20) << op;
    EXPECT_GT(s["median_ms"].get<double>(), 0.0) << op;
    EXPECT_LE(s["min_ms"].get<double>(), s["median_ms"].get<double>()) << op;
    EXPECT_LE(s["median_ms"].get<double>(), s["max_ms"].get<double>()) << op;
    EXPECT_NE(r.out.find(op), std::string::npos) << "printed table lacks " << op;
  }
  // The learning stage: the scene alone, then 1, 2, 4 and 8 objects, each costing more.
  const auto& rows = report["learning"]["rows"];
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i]["objects"], std::vector<int>({0, 1, 2, 4, 8})[i]);
    EXPECT_GT(rows[i]["median_ms"].get<double>(), 0.0);
  }
  EXPECT_GT(rows[4]["median_ms"].get<double>(), rows[1]["median_ms"].get<double>());
  EXPECT_GT(report["learning"]["first_object_ms"].get<double>(), 0.0);
  for (const char* stage : {"raycast", "preprocess", "track", "integrate", "host"}) {
    EXPECT_GT(report["learning"]["first_object_stage_ms"][stage]["median"].get<double>(), 0.0) << stage;
  }
  EXPECT_NE(r.out.find("learn_1_stages"), std::string::npos);
  EXPECT_NE(r.out.find("learn_8_objects"), std::string::npos);
  // The baseline of the object's window: one object in whole frames (speed is not asserted here).
  EXPECT_GT(report["learning"]["one_object_whole_frames"]["median_ms"].get<double>(), 0.0);
  EXPECT_NE(r.out.find("learn_1_whole_frame"), std::string::npos);
}

}  // namespace
}  // namespace slamm
