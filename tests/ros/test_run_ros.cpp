// `slamm run --ros` end to end (issue 7): a master on loopback that the test starts, `slamm sim
// --ros` (the simulated Baxter and its head camera on the wire) and `slamm run --ros` as separate
// processes - the arm is driven only over ROS. On a scene of one box and a paper sheet the live
// run must verify what the in-process run verifies, where it verifies it, and reject what it
// rejects. And when the robot's node dies mid-poke (the sheet's, after the box's model was
// written) the run stops with one line naming the joint states, writes its report and keeps the
// model it had written.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "tests/ros/ros_test_graph.h"
#include "tests/support/cli.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

namespace fs = std::filesystem;
using test::read_json;
using test::run_slamm;

const std::string kScene = SLAMM_SOURCE_DIR "/tests/e2e/scenes/box_and_paper.json";

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int count(const std::string& text, const std::string& needle) {
  int n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// The candidate (candidates.json: its centroid and extents as discovery estimated them) a
// verified object came from.
nlohmann::json candidate_of(const fs::path& out, const nlohmann::json& object) {
  const nlohmann::json all = read_json(out / "candidates.json");
  for (const auto& c : all["candidates"]) {
    if (c["id"] == object["candidate"]) return c;
  }
  ADD_FAILURE() << "no candidate " << object["candidate"] << " in " << out / "candidates.json";
  return nullptr;
}

TEST(RunRos, VerifiesWhatTheInProcessRunVerifies) {
  const test::TempDir dir;
  const fs::path here = dir.path() / "in_process", live = dir.path() / "ros";
  // As many exploration frames as the live run's stop-and-go sweep takes.
  const auto ref = run_slamm("run --scene '" + kScene + "' --out '" + here.string() + "' --explore-frames 40");
  ASSERT_EQ(ref.status, 0) << ref.out << ref.err;

  const test::RosMaster master;
  test::SimRobotProcess sim({"--scene", kScene}, /*camera=*/true);
  const auto run = run_slamm("run --ros --scene '" + kScene + "' --out '" + live.string() + "'");
  ASSERT_EQ(run.status, 0) << run.out << run.err << sim.log();
  EXPECT_NE(run.out.find("camera wait"), std::string::npos) << "frames came from the camera topics";

  const nlohmann::json a = read_json(here / "report.json"), b = read_json(live / "report.json");
  ASSERT_GE(a["objects"].size(), 1u) << a.dump(1);
  ASSERT_EQ(b["objects"].size(), a["objects"].size()) << b.dump(1);
  EXPECT_EQ(b["rejected"].size(), a["rejected"].size()) << b.dump(1);
  EXPECT_TRUE(b["stopped"].is_null());
  // The same objects: for each one the in-process run verified, one the live run verified from a
  // candidate where discovery saw the same thing (centroid within 3 cm, box extents within 2 cm).
  // Not the models' extents: those differ by what each run's frames fused.
  for (const auto& o : a["objects"]) {
    const nlohmann::json ca = candidate_of(here, o);
    ASSERT_FALSE(ca.is_null());
    bool found = false;
    for (const auto& p : b["objects"]) {
      const nlohmann::json cb = candidate_of(live, p);
      ASSERT_FALSE(cb.is_null());
      double d2 = 0;
      for (std::size_t k = 0; k < 3; ++k) {
        const double d = ca["centroid_world"][k].get<double>() - cb["centroid_world"][k].get<double>();
        d2 += d * d;
      }
      if (std::sqrt(d2) > 0.03) continue;
      found = true;
      for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_NEAR(cb["extents_m"][k].get<double>(), ca["extents_m"][k].get<double>(), 0.02) << "axis " << k;
      }
      EXPECT_TRUE(p["learned"].get<bool>());
      EXPECT_TRUE(fs::is_regular_file(live / p["file"].get<std::string>()));
    }
    EXPECT_TRUE(found) << "the live run has no verified object within 3 cm of the in-process run's object "
                       << o["id"] << " (" << o["name_gt"] << ")\n" << b.dump(1);
  }
}

TEST(RunRos, WhenTheRobotDiesTheRunStopsAndKeepsItsModels) {
  const test::TempDir dir;
  const fs::path out = dir.path() / "ros", log = dir.path() / "run.log";
  const test::RosMaster master;
  test::SimRobotProcess sim({"--scene", kScene}, /*camera=*/true);
  const pid_t run = test::spawn({SLAMM_BINARY, "run", "--ros", "--scene", kScene, "--out", out.string()}, log.string());

  // Mid-way through the second poke's trajectory: the robot's node dies.
  const auto until = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (count(read_text(log), ": poke with the") < 2 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ASSERT_EQ(count(read_text(log), ": poke with the"), 2) << read_text(log);
  std::this_thread::sleep_for(std::chrono::seconds(3));
  sim.kill_now();

  int status = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  pid_t done = 0;
  while ((done = waitpid(run, &status, WNOHANG)) == 0 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (done == 0) {
    kill(run, SIGKILL);
    waitpid(run, &status, 0);
    FAIL() << "slamm run --ros did not stop after the robot died\n" << read_text(log);
  }
  const std::string text = read_text(log);
  ASSERT_TRUE(WIFEXITED(status)) << "it crashed\n" << text;
  EXPECT_NE(WEXITSTATUS(status), 0) << text;
  EXPECT_NE(text.find("slamm: error: the run stopped"), std::string::npos) << text;
  EXPECT_NE(text.find("/robot/joint_states"), std::string::npos) << "the reason names the joint states\n" << text;

  // The box is poked first (box_and_paper.json): its model was written before the robot died.
  const nlohmann::json report = read_json(out / "report.json");
  ASSERT_TRUE(report["stopped"].is_string()) << report.dump(1);
  int kept = 0;
  for (const auto& o : report["objects"]) {
    if (!o["learned"].get<bool>()) continue;
    EXPECT_GT(fs::file_size(out / o["file"].get<std::string>()), 0u) << o.dump();
    ++kept;
  }
  EXPECT_EQ(kept, 1) << "the box's model, learned before the robot died\n" << report.dump(1);
  for (const auto& e : fs::directory_iterator(out / "objects")) {
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << "a half-written file: " << e.path();
  }
}

}  // namespace
}  // namespace slamm
