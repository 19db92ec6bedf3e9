// What a finished `slamm run` must show, judged against the simulator's ground truth (the
// `truth` and `name_gt` fields the run writes for evaluation): every real object verified and
// learned with a model that passes the Khronos glTF validator, the candidates that must not be
// objects rejected for the right reason, nothing else reported, and the models' shape errors.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "tests/support/cli.h"

namespace slamm::test {

struct RunExpectation {
  std::set<std::string> objects;                 // truth names: verified and learned
  std::map<std::string, std::string> rejected;   // truth name -> how its reason starts
  int within_3mm = 0;                            // models with a mean shape error <= 3 mm
  double worst_mm = 10;                          // no model beyond this
  // With --grasp: the object that was grasped, held to the end and turned before the camera,
  // and the least share of its four sides and of its whole surface (the bottom aside) that its
  // model covers (surface_coverage); with `regrasped`, put back and grasped again: that grasp
  // holds, or the object slips out and what the slip fused is undone (README: whether the
  // regrasp holds turns on rounding in E and F).
  std::string grasped;
  double grasped_least_side = 0;
  double grasped_coverage = 0;
  bool regrasped = false;
};

inline void expect_valid_glb(const std::filesystem::path& glb) {
  const std::string validate = std::string("'") + SLAMM_NODE + "' '" + SLAMM_VALIDATE_GLTF + "' '" + glb.string() +
                               "' > /dev/null";
  EXPECT_EQ(std::system(validate.c_str()), 0) << glb << " fails the Khronos glTF validator";
}

inline void expect_run(const std::filesystem::path& out, const RunExpectation& expected, const std::string& log) {
  const auto v = read_json(out / "verification.json");
  std::set<std::string> verified;
  for (const auto& c : v["candidates"]) {
    const std::string truth = c["truth"];
    if (c["verdict"] == "verified") verified.insert(truth);
    EXPECT_NE(truth, "background") << "candidate " << c["name"] << " is table or floor";
  }
  EXPECT_EQ(verified, expected.objects) << log;
  for (const char* f : {"scene.glb", "scene.ply", "trajectory.txt", "candidates.json", "metrics.json"}) {
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
  }
  const auto metrics = read_json(out / "metrics.json");
  EXPECT_EQ(metrics["tracking_failures"], 0);
  // The simulated head's kinematics are exact: SLAM's camera stays within a centimetre of them.
  EXPECT_LT(metrics["explore_slam_vs_head"]["m"]["max"].get<double>(), 0.01) << metrics.dump(1);
  EXPECT_TRUE(std::filesystem::exists(out / "figures" / "discovery_000000.png"));

  const auto report = read_json(out / "report.json");
  // Where the learned frames spent their time: every stage ran (E not on the frames before the
  // object moves), on the device and the host.
  for (const char* stage : {"raycast", "preprocess", "track", "integrate", "host"}) {
    EXPECT_GT(report["per_object_stage_ms"][stage]["mean"].get<double>(), 0.0) << stage << ": " << report.dump(1);
  }
  std::set<std::string> learned;
  int within = 0;
  for (const auto& o : report["objects"]) {
    const std::string name = o["name_gt"];
    ASSERT_TRUE(o["learned"].get<bool>()) << name << ": " << o.dump();
    learned.insert(name);
    EXPECT_GT(o["frames_fused"].get<int>(), 5) << name;
    expect_valid_glb(out / o["file"].get<std::string>());
    EXPECT_TRUE(std::filesystem::exists(out / o["ply"].get<std::string>())) << name;
    const double e = o["surface_error_mm"];
    within += e <= 3.0;
    if (name == expected.grasped) {
      EXPECT_EQ(o["action"], "grasp") << o.dump(1);
      EXPECT_EQ(o["grasp"]["result"], "held") << o.dump(1);
      EXPECT_GE(o["surface_coverage"]["least_side"].get<double>(), expected.grasped_least_side) << o.dump(1);
      EXPECT_GE(o["surface_coverage"]["all"].get<double>(), expected.grasped_coverage) << o.dump(1);
      EXPECT_TRUE(o["surface_coverage"].contains("bottom")) << o.dump(1);
      if (expected.regrasped) {
        const auto& regrasp = o["grasp"]["regrasp"];
        const std::string result = regrasp["result"];
        EXPECT_TRUE(result == "held" || result == "dropped") << o.dump(1);
        // What each phase left of the model: the poke's, the grasp's and the regrasp's.
        ASSERT_EQ(o["phases"].size(), 3u) << o.dump(1);
        EXPECT_EQ(o["phases"][0]["after"], "poke");
        EXPECT_EQ(o["phases"][1]["after"], "grasp");
        EXPECT_EQ(o["phases"][2]["after"], "regrasp");
        EXPECT_EQ(o["phases"][2]["surface_error_mm"], o["surface_error_mm"]) << "the last phase is the model";
        if (result == "dropped") {
          EXPECT_TRUE(regrasp.contains("frames_undone")) << o.dump(1);
          EXPECT_EQ(o["phases"][2]["frames_fused"], o["phases"][1]["frames_fused"]) << "the slip is undone";
        }
      }
      EXPECT_LE(e, 3.0) << o.dump(1);
    }
    EXPECT_LT(e, expected.worst_mm) << name;
  }
  EXPECT_EQ(learned, expected.objects);
  EXPECT_GE(within, expected.within_3mm) << report.dump(1);
  std::map<std::string, std::string> rejected;
  for (const auto& r : report["rejected"]) rejected[r["truth"].get<std::string>()] = r["reason"].get<std::string>();
  EXPECT_EQ(rejected.size(), expected.rejected.size()) << report["rejected"].dump(1);
  for (const auto& [truth, reason] : expected.rejected) {
    ASSERT_TRUE(rejected.contains(truth)) << truth << " is not among the rejected: " << report["rejected"].dump(1);
    EXPECT_EQ(rejected[truth].rfind(reason, 0), 0u) << truth << ": " << rejected[truth];
  }
}

}  // namespace slamm::test
