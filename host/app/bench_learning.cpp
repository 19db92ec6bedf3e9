#include "host/app/bench_learning.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <thread>
#include <optional>
#include <deque>
#include <vector>

#include "host/core/stats.h"
#include "host/core/worker_pool.h"
#include "host/objects/object_learner.h"
#include "host/pipeline/motion_watch.h"
#include "host/pipeline/object_stage_timings.h"
#include "host/sim/render_world.h"
#include "host/sim/scene_renderer.h"
#include "host/slam/scene_slam.h"
#include "host/slam/volume_fit.h"
#include "robot/kinematics/robot_model.h"
#include "robot/sim/scene_parser.h"
#include "robot/sim/shape_geometry.h"

namespace slamm::app {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// The object's bounding box along its own axes, from the scene description: the boxes the
// learners start from (a run's come from discovery; their accuracy does not change the cost).
OrientedBox object_box(const sim::SceneObject& o, const Pose& T_world_object) {
  Eigen::Vector3d lo, hi;
  for (int a = 0; a < 3; ++a) {
    const Eigen::Vector3d axis = T_world_object.linear().col(a);
    double l = 1e9, h = -1e9;
    for (const auto& part : o.parts) {
      const Pose T = T_world_object * part.T_object_part;
      h = std::max(h, axis.dot(sim::support_point(part.shape, T, axis)));
      l = std::min(l, axis.dot(sim::support_point(part.shape, T, -axis)));
    }
    lo(a) = l;
    hi(a) = h;
  }
  OrientedBox box;
  box.axes = T_world_object.linear();
  box.centre = box.axes * (lo + hi) / 2;
  box.extents = hi - lo;
  return box;
}

}  // namespace

void bench_learning(engine::Context& context, int frames, nlohmann::json& report) {
  const robot::RobotModel baxter = robot::baxter_model();
  const sim::Scene scene = sim::default_scene();
  SceneRenderer renderer(context, scene, baxter);
  SimState state = initial_sim_state(scene);
  // Two frames of the still scene (their depth noise differs), watched in turn.
  std::vector<SimFrame> views;
  for (std::uint32_t t = 0; t < 2; ++t) {
    state.frame_index = t;
    views.push_back(renderer.render(state));
  }
  const Intrinsics k = views[0].intrinsics;
  const Pose camera = views[0].T_world_camera;
  SceneSlamConfig config;
  config.volume = fit_volume(views[0].depth_mm, k, camera, config.preprocess, {.resolution = 256, .max_depth = 2.0});
  SceneSlam slam(context, k, config, camera);
  slam.process_frame(views[0].depth_mm, views[0].rgba);
  MotionWatch watch(context, scene, baxter, k);
  discovery::SupportPlane table;
  table.normal = scene.table.T_world_table.linear().col(2);
  table.offset = table.normal.dot(scene.table.T_world_table.translation());

  // Wall-clock ms per watched frame of the scene and n object learners, on `threads` workers.
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  const auto measure = [&](int n, const objects::ObjectLearnerConfig& learner_config, int threads,
                           ObjectStageTimings* first_stages = nullptr) {
    WorkerPool pool(std::min(n, threads));
    std::deque<objects::ObjectLearner> learners;  // not movable (they own GPU streams)
    // What Gamma would see while the robot pushes them: every object's footprint moved. A
    // learner fuses an object that has not moved where it stands, without E; in a run E tracks
    // it on every frame of its manipulation, and E is the learner's dearest stage.
    cv::Mat1b moved(k.height, k.width, std::uint8_t{0});
    for (int i = 0; i < n; ++i) {
      const auto o = static_cast<std::size_t>(i) % scene.objects.size();  // 8 > 6 objects: some twice
      const OrientedBox box = object_box(scene.objects[o], state.object_poses[o]);
      learners.emplace_back(context, k, box, table, learner_config);
      const auto footprint = box_footprint(box, camera, k);
      cv::Mat1i label(k.height, k.width, 0);
      if (footprint) {
        label.setTo(1, *footprint);
        moved.setTo(255, *footprint);
      }
      learners.back().seed({{&views[0].depth_mm, &views[0].rgba, camera}}, {label}, 1);
    }
    std::vector<double> ms;
    for (int f = 0; f < frames; ++f) {
      const SimFrame& v = views[static_cast<std::size_t>(f % 2)];
      const auto start = Clock::now();
      slam.view_frame(v.depth_mm, v.rgba, camera);
      // Gamma runs on every watched frame of a run; here the objects' motion is `moved`.
      static_cast<void>(watch.observe(slam, state.robot));
      // Each learner records and submits its own command buffers: one object's GPU work runs
      // while another's host side reads back, solves and masks.
      std::vector<std::function<void()>> tasks;
      for (auto& l : learners) {
        tasks.emplace_back([&] {
          const auto r = l.observe({&v.depth_mm, &v.rgba, camera}, watch.robot_mask(), moved);
          if (first_stages && &l == &learners.front()) first_stages->add(r);
        });
      }
      pool.run_all(tasks);
      ms.push_back(ms_since(start));
    }
    return summarize(ms);
  };
  nlohmann::json rows = nlohmann::json::array();
  double first_object_ms = 0;
  ObjectStageTimings first_stages;  // of the one object
  for (const int n : {0, 1, 2, 4, 8}) {
    const Summary s = measure(n, {}, cores, n == 1 ? &first_stages : nullptr);
    if (n == 1) first_object_ms = s.median - rows[0]["median_ms"].get<double>();
    const double scene_ms = rows.empty() ? s.median : rows[0]["median_ms"].get<double>();
    const double per_extra = n > 1 ? (s.median - scene_ms - first_object_ms) / (n - 1) : 0;
    fmt::print("{:<20} {:>10.1f} ms per frame median ({:.1f} min, {:.1f} max){}\n",
               n == 0 ? std::string("learn_scene_only") : fmt::format("learn_{}_objects", n), s.median, s.min, s.max,
               n > 1 ? fmt::format("; each object after the first {:.1f} ms ({:.2f} of the first's {:.1f})", per_extra,
                                   per_extra / first_object_ms, first_object_ms)
                     : "");
    rows.push_back({{"objects", n}, {"median_ms", s.median}, {"min_ms", s.min}, {"max_ms", s.max},
                    {"extra_object_over_first", n > 1 ? per_extra / first_object_ms : 0.0}});
  }
  const nlohmann::json stages = first_stages.json();
  fmt::print("{:<20} raycast {:.1f}, preprocess {:.1f}, track {:.1f}, integrate {:.1f} ms on the device, host {:.1f} ms "
             "(medians)\n",
             "learn_1_stages", stages["raycast"]["median"].get<double>(), stages["preprocess"]["median"].get<double>(),
             stages["track"]["median"].get<double>(), stages["integrate"]["median"].get<double>(),
             stages["host"]["median"].get<double>());
  // The baseline of the object's window: one object processed in whole frames.
  objects::ObjectLearnerConfig whole;
  whole.model.windowed = false;
  const Summary w = measure(1, whole, 1);
  const double whole_ms = w.median - rows[0]["median_ms"].get<double>();
  fmt::print("{:<20} {:>10.1f} ms per frame median ({:.1f} min, {:.1f} max); the object {:.1f} ms, {:.1f}x its "
             "window's {:.1f}\n",
             "learn_1_whole_frame", w.median, w.min, w.max, whole_ms, whole_ms / first_object_ms, first_object_ms);
  // The baseline of the worker pool: two objects one after another on the caller's thread.
  const Summary serial = measure(2, {}, 1);
  const double serial_extra = serial.median - rows[0]["median_ms"].get<double>() - first_object_ms;
  fmt::print("{:<20} {:>10.1f} ms per frame median ({:.1f} min, {:.1f} max); the second object {:.1f} ms ({:.2f} of "
             "the first's) without the pool's {} threads\n",
             "learn_2_one_thread", serial.median, serial.min, serial.max, serial_extra, serial_extra / first_object_ms,
             cores);
  report["learning"] = {{"frames", frames},
                        {"threads", cores},
                        {"two_objects_one_thread", {{"median_ms", serial.median}, {"min_ms", serial.min},
                                                    {"max_ms", serial.max}}},
                        {"width", k.width},
                        {"height", k.height},
                        {"rows", rows},
                        {"first_object_ms", first_object_ms},
                        {"first_object_stage_ms", stages},
                        {"one_object_whole_frames", {{"median_ms", w.median}, {"min_ms", w.min}, {"max_ms", w.max},
                                                     {"object_ms", whole_ms}}}};
}

}  // namespace slamm::app
