// `slamm sim` end to end: a short explore writes the whole frame-folder data set (colour,
// depth, pose, mask per frame, intrinsics, objects.json, robot.json) that `slamm fuse` reads;
// a planned poke moves its object; bad inputs are one-line errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "engine/context.h"
#include "host/pipeline/sim_bench.h"
#include "host/pipeline/sim_job.h"
#include "robot/sim/scene_parser.h"
#include "tests/support/cli.h"
#include "tests/support/temp_dir.h"

namespace slamm {
namespace {

using test::expect_one_line_error;
using test::read_json;
using test::run_slamm;
using test::TempDir;


// The default scene with a small camera (same field of view), for runs of many frames.
std::filesystem::path write_small_camera_scene(const TempDir& dir) {
  nlohmann::json scene = nlohmann::json::parse(sim::default_scene_json());
  auto& cam = scene["camera"];
  cam["width"] = 160;
  cam["height"] = 120;
  cam["intrinsics"] = {{"fx", 131.25}, {"fy", 131.25}, {"cx", 79.5}, {"cy", 59.5}};
  const auto path = dir.path() / "small.json";
  std::ofstream(path) << scene.dump(1);
  return path;
}

TEST(SimCli, ShortExploreWritesTheDataSetAndFuseReadsIt) {
  const TempDir out, fused;
  constexpr int kFrames = 6;
  const auto r = run_slamm("sim --out '" + out.path().string() + "' --frames 6 --script explore");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const sim::Scene scene = sim::default_scene();
  ASSERT_TRUE(std::filesystem::exists(out.path() / "camera-intrinsics.txt"));
  for (int i = 0; i < kFrames; ++i) {
    char stem[32];
    std::snprintf(stem, sizeof stem, "frame-%06d", i);
    const auto base = out.path() / stem;
    const cv::Mat colour = cv::imread(base.string() + ".color.png", cv::IMREAD_UNCHANGED);
    ASSERT_FALSE(colour.empty()) << stem;
    EXPECT_EQ(colour.cols, scene.camera.width);
    EXPECT_EQ(colour.rows, scene.camera.height);
    EXPECT_EQ(colour.channels(), 3);
    const cv::Mat depth = cv::imread(base.string() + ".depth.png", cv::IMREAD_UNCHANGED);
    ASSERT_EQ(depth.type(), CV_16UC1) << stem;
    EXPECT_GT(cv::countNonZero(depth), depth.total() / 4) << stem;
    const cv::Mat mask = cv::imread(base.string() + ".mask.png", cv::IMREAD_UNCHANGED);
    ASSERT_EQ(mask.type(), CV_16UC1) << stem;
    std::set<int> ids;
    for (int y = 0; y < mask.rows; ++y)
      for (int x = 0; x < mask.cols; ++x) ids.insert(mask.at<std::uint16_t>(y, x));
    EXPECT_GE(ids.size(), 3u) << stem << ": the table and some objects";
    EXPECT_TRUE(std::filesystem::exists(base.string() + ".pose.txt")) << stem;
  }
  EXPECT_FALSE(std::filesystem::exists(out.path() / "frame-000006.color.png"));
  const auto objects = read_json(out.path() / "objects.json");
  ASSERT_EQ(objects["objects"].size(), scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const auto& o = objects["objects"][i];
    EXPECT_EQ(o["name"], scene.objects[i].name);
    EXPECT_EQ(o["id"], i + 1);
    for (const char* key : {"shape", "size", "colour"}) EXPECT_TRUE(o.contains(key)) << key;
    EXPECT_EQ(o["poses"].size(), static_cast<std::size_t>(kFrames));
  }
  const auto robot = read_json(out.path() / "robot.json");
  ASSERT_EQ(robot["frames"].size(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(robot["frames"][0]["left"].size(), 7u);
  // The head pans: the last frame's pan differs from the first.
  EXPECT_GT(std::abs(robot["frames"][kFrames - 1]["head_pan"].get<double>() -
                     robot["frames"][0]["head_pan"].get<double>()),
            0.05);

  const auto f = run_slamm("fuse --dataset '" + out.path().string() + "' --out '" + fused.path().string() +
                           "' --max-frames 4 --resolution 64");
  ASSERT_EQ(f.status, 0) << f.out << f.err;
  // The frames are 1/20 s apart (the scene camera's 20 FPS), not the 1/30 s of a frame folder
  // that does not say its rate: fuse's trajectory (TUM lines: time first) steps by 0.05 s.
  std::ifstream trajectory(fused.path() / "trajectory.txt");
  ASSERT_TRUE(trajectory) << "fuse wrote no trajectory.txt";
  std::vector<double> times;
  for (std::string line; std::getline(trajectory, line);) {
    if (line.empty() || line[0] == '#') continue;
    times.push_back(std::stod(line));
  }
  ASSERT_EQ(times.size(), 4u);
  for (std::size_t i = 0; i < times.size(); ++i) EXPECT_NEAR(times[i], 0.05 * static_cast<double>(i), 1e-6) << i;
}

TEST(SimCli, PokeMovesTheObject) {
  const TempDir dir, out;
  const auto scene_path = write_small_camera_scene(dir);
  const std::string name = "yellow_button";
  const auto r = run_slamm("sim --scene '" + scene_path.string() + "' --out '" + out.path().string() +
                           "' --script poke:" + name);
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto objects = read_json(out.path() / "objects.json");
  for (const auto& o : objects["objects"]) {
    const auto& poses = o["poses"];
    ASSERT_GE(poses.size(), 2u);
    const double dx = poses.back()[0].get<double>() - poses.front()[0].get<double>();
    const double dy = poses.back()[1].get<double>() - poses.front()[1].get<double>();
    const double dz = poses.back()[2].get<double>() - poses.front()[2].get<double>();
    const double moved = std::sqrt(dx * dx + dy * dy + dz * dz);
    std::printf("[ measure  ] poke %s: %s moved %.1f mm over %zu frames\n", name.c_str(),
                o["name"].get<std::string>().c_str(), 1e3 * moved, poses.size());
    if (o["name"] == name) {
      EXPECT_GE(moved, 0.02) << r.out;
    }
  }
}

// The bench's `sim` figure: explore at the default scene's camera size, in memory.
TEST(SimCli, BenchReportsTheExploreFrameRate) {
  engine::Context context;
  const SimExploreTiming t = bench_sim_explore(context, sim::default_scene(), 5);
  std::printf("[ measure  ] sim explore %d frames: %.1f fps (render %.1f ms, physics %.1f ms per frame)\n",
              t.frames, t.fps, t.render_ms, t.physics_ms);
  EXPECT_EQ(t.frames, 5);
  EXPECT_GT(t.fps, 0.0);
  EXPECT_GT(t.render_ms, 0.0);
  EXPECT_GT(t.physics_ms, 0.0);
}

// SimSession simulates and renders the next frame while its sink works on this one (two frames
// in flight): inside the sink, what the session says (idle, holding, dropped) is still what
// the sink's frame shows, i.e. what it said when the last step returned, though the world has
// moved on meanwhile. The poke makes it change once, from busy to idle.
TEST(SimSession, TheSinkSeesItsOwnFramesStateWhileTheNextIsSimulated) {
  engine::Context context;
  const TempDir dir;
  const sim::Scene scene = sim::load_scene(write_small_camera_scene(dir));
  SimSession session(context, scene, parse_sim_script("poke:yellow_button"));
  ASSERT_FALSE(session.idle());  // the poke is queued
  bool idle_between = session.idle();
  int expected_index = 0, changes = 0;
  for (bool more = true; more;) {
    more = session.step([&](const SimRecord& r) {
      EXPECT_EQ(r.index, expected_index++);
      const bool idle = session.idle();
      const auto holding = session.holding();
      EXPECT_EQ(idle, idle_between) << "frame " << r.index;
      // The physics of the next frame runs meanwhile (a few ms; the render after it).
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
      EXPECT_EQ(session.idle(), idle) << "frame " << r.index;
      EXPECT_EQ(session.holding(), holding) << "frame " << r.index;
      EXPECT_FALSE(session.dropped().has_value()) << "frame " << r.index;
    });
    changes += session.idle() != idle_between ? 1 : 0;
    idle_between = session.idle();
  }
  EXPECT_TRUE(idle_between);  // the poke ended, and the session after it settled
  EXPECT_EQ(changes, 1);
  EXPECT_GT(expected_index, 20);
}

TEST(SimCli, RejectsAnUnknownObject) {
  const TempDir out;
  expect_one_line_error(run_slamm("sim --out '" + out.path().string() + "' --script poke:no_such_thing"),
                        "no_such_thing");
}

TEST(SimCli, RejectsABadScript) {
  const TempDir out;
  expect_one_line_error(run_slamm("sim --out '" + out.path().string() + "' --script dance"), "dance");
  expect_one_line_error(run_slamm("sim --out '" + out.path().string() + "' --script grasp:"), "grasp:");
  expect_one_line_error(run_slamm("sim --out '" + out.path().string() + "' --explore-frames 50"),
                        "--explore-frames: goes with --script demo or demo:NAME");
  expect_one_line_error(run_slamm("sim --out '" + out.path().string() + "' --script demo --explore-frames 0"),
                        "--explore-frames: must be at least 1");
}

TEST(SimCli, RejectsAnUnreadableScene) {
  const TempDir dir, out;
  expect_one_line_error(run_slamm("sim --scene '" + (dir.path() / "missing.json").string() + "' --out '" +
                                  out.path().string() + "'"),
                        "missing.json");
  const auto bad = dir.path() / "bad.json";
  std::ofstream(bad) << "{ not json";
  expect_one_line_error(run_slamm("sim --scene '" + bad.string() + "' --out '" + out.path().string() + "'"),
                        "bad.json");
}

TEST(SimCli, RejectsZeroFrames) {
  const TempDir out;
  expect_one_line_error(run_slamm("sim --out '" + out.path().string() + "' --frames 0"), "--frames");
}

}  // namespace
}  // namespace slamm
