// `slamm bench`: GPU time of every operator at 640x480 - preprocessing, and fusion, ray casting
// (with and without brick leaps) and one tracking iteration at each TSDF resolution - over
// >= 20 runs after warm-up, from the engine's timestamp queries. Prints median/min/max per
// operator; then IK time per solve and the simulated camera's time per frame; --json FILE
// writes the same numbers.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "engine/context.h"
#include "engine/stream.h"
#include "host/app/bench_learning.h"
#include "host/app/bench_robot_sim.h"
#include "host/app/commands.h"
#include "host/core/stats.h"
#include "host/io/atomic_file.h"
#include "host/io/frame_folder.h"
#include "host/slam/icp_tracker.h"
#include "host/slam/preprocessor.h"
#include "host/slam/raycaster.h"
#include "host/slam/reference_pyramid.h"
#include "host/slam/scene_slam.h"
#include "host/slam/tsdf_integrator.h"
#include "host/slam/tsdf_volume.h"
#include "host/slam/synthetic_frame.h"

namespace slamm::app {
namespace {

struct Options {
  int runs = 30;
  int warmup = 5;
  std::optional<std::filesystem::path> dataset;
  std::optional<std::filesystem::path> json;
  std::vector<int> resolutions{256, 512};
  bool skip_robot = false;
  bool skip_discovery = false;
  bool skip_learning = false;
};

// Per operator, the GPU ms of each measured run; scopes of one name within a run (one per
// pyramid level, say) are summed.
class Samples {
 public:
  // Records `record` into a fresh submission warmup + runs times; keeps the measured runs'
  // timings under `prefix` + scope name, and their sum under `total` when given.
  template <class Record>
  void measure(engine::Stream& s, const Options& o, const std::string& suffix, const std::string& total, Record&& record) {
    for (int run = 0; run < o.warmup + o.runs; ++run) {
      s.begin();
      record(s);
      s.submit_and_wait();
      if (run < o.warmup) continue;
      std::map<std::string, double> per_run;
      double sum = 0;
      for (const auto& t : s.timings()) {
        per_run[t.name + suffix] += t.ms;
        sum += t.ms;
      }
      if (!total.empty()) per_run[total] = sum;
      for (const auto& [name, ms] : per_run) values_[name].push_back(ms);
    }
  }
  const std::map<std::string, std::vector<double>>& values() const { return values_; }
  std::vector<double>& values_for(const std::string& name) { return values_[name]; }

 private:
  std::map<std::string, std::vector<double>> values_;
};

void run(const Options& o) {
  // The input: the first frame of a data set when given, else the procedural scene.
  Intrinsics k;
  Image<std::uint16_t> depth;
  Image<std::uint32_t> rgba;
  std::string source = "synthetic 640x480 scene";
  if (o.dataset) {
    const io::FrameFolder folder(*o.dataset);
    auto frame = folder.load(0);
    k = folder.intrinsics();
    depth = std::move(frame.depth);
    rgba = std::move(frame.rgba);
    source = (*o.dataset / folder.depth_path(0).filename()).string();
  } else {
    auto f = make_synthetic_frame(1);
    k = f.intrinsics;
    depth = std::move(f.depth);
    rgba = std::move(f.rgba);
  }

  engine::Context context;
  Preprocessor pre(context, k, SceneSlamConfig{}.preprocess);  // the scene's
  engine::Stream stream(context);
  pre.upload(depth, rgba);
  Samples samples;
  samples.measure(stream, o, "", "preprocess_total", [&](engine::Stream& s) { pre.record(s); });

  // The TSDF operators at each resolution, on a 3 m cube 0.2-3.2 m in front of the camera
  // holding this frame fused once (so that ray casting and tracking see a surface).
  const TsdfIntegrator integrator(context, k);
  const Raycaster raycaster(context), raycaster_every_brick(context, false);
  const IcpTracker tracker(context, k);
  ReferencePyramid reference(context, k, PreprocessParams{});
  std::map<int, std::uint32_t> kept_bricks;  // what fusion's culling kept, per resolution
  for (const int n : o.resolutions) {
    const std::string tag = fmt::format("_{}", n);
    TsdfVolume volume(context, {n, 3.0, Pose(Eigen::Translation3d(-1.5, -1.5, 0.2)), 5.0, 100.0f});
    stream.begin();
    volume.clear(stream);
    stream.barrier();
    integrator.record(stream, volume, pre.raw_metres(), pre.level(0).normal, pre.rgba(), nullptr, Pose::Identity());
    stream.submit_and_wait();
    samples.measure(stream, o, tag, "", [&](engine::Stream& s) {
      integrator.record(s, volume, pre.raw_metres(), pre.level(0).normal, pre.rgba(), nullptr, Pose::Identity());
    });
    kept_bricks[n] = volume.kept_bricks(context);
    std::vector<RaycastMaps> maps;
    for (int l = 0; l < 3; ++l) maps.emplace_back(context, k.level(l));
    samples.measure(stream, o, tag, "", [&](engine::Stream& s) {
      raycaster.record(s, volume, maps[0], Pose::Identity());
    });
    samples.measure(stream, o, tag + "_every_brick", "", [&](engine::Stream& s) {
      raycaster_every_brick.record(s, volume, maps[0], Pose::Identity());
    });
    samples.measure(stream, o, tag + "_3_levels", "", [&](engine::Stream& s) {
      for (const auto& m : maps) raycaster.record(s, volume, m, Pose::Identity());
    });
    // What E uses: one cast and the coarse levels derived from it (compare with _3_levels).
    samples.measure(stream, o, tag + "_in_reference", "reference_pyramid" + tag, [&](engine::Stream& s) {
      reference.record(s, raycaster, volume, Pose::Identity());
    });
    // The scene's E (SceneSlamConfig): cast at level 1, level 2 derived from it.
    samples.measure(stream, o, tag + "_in_reference_L1", "reference_pyramid_L1" + tag, [&](engine::Stream& s) {
      reference.record(s, raycaster, volume, Pose::Identity(), {}, 1);
    });
    // One Gauss-Newton iteration of E at level 0 (a frame takes up to 10 + 5 + 4).
    const auto& l0 = pre.level(0);
    const TrackingLevel live{&l0.vertex, &l0.normal, &l0.intensity, l0.intrinsics};
    const TrackingLevel ref{&maps[0].vertex, &maps[0].normal, &maps[0].intensity, maps[0].intrinsics};
    const auto& l1 = pre.level(1);
    const TrackingLevel live1{&l1.vertex, &l1.normal, &l1.intensity, l1.intrinsics};
    const TrackingLevel ref1{&maps[1].vertex, &maps[1].normal, &maps[1].intensity, maps[1].intrinsics};
    for (int run = 0; run < o.warmup + o.runs; ++run) {
      double ms0 = 0, ms1 = 0;
      tracker.reduce(stream, live, ref, 0, Pose::Identity(), &ms0);
      tracker.reduce(stream, live1, ref1, 1, Pose::Identity(), &ms1);
      if (run >= o.warmup) {
        samples.values_for("track_iteration_L0" + tag).push_back(ms0);
        samples.values_for("track_iteration_L1" + tag).push_back(ms1);
      }
    }
  }
  nlohmann::json report;
  report["device"] = context.info().name;
  report["input"] = source;
  report["width"] = k.width;
  report["height"] = k.height;
  report["runs"] = o.runs;
  report["warmup"] = o.warmup;
  fmt::print("slamm bench: preprocess on {} ({}x{}), {} runs after {} warm-up, device: {}\n", source,
             k.width, k.height, o.runs, o.warmup, context.info().name);
  fmt::print("{:<20} {:>10} {:>10} {:>10}\n", "operator (GPU ms)", "median", "min", "max");
  for (const auto& [name, values] : samples.values()) {
    const Summary s = summarize(values);
    fmt::print("{:<20} {:>10.3f} {:>10.3f} {:>10.3f}\n", name, s.median, s.min, s.max);
    report["operators"][name] = {{"median_ms", s.median}, {"min_ms", s.min}, {"max_ms", s.max},
                                 {"mean_ms", s.mean}, {"count", s.count}};
  }
  for (const auto& [n, kept] : kept_bricks) {
    const auto total = static_cast<std::uint64_t>(n / 8) * static_cast<std::uint64_t>(n / 8) * static_cast<std::uint64_t>(n / 8);
    fmt::print("fusion at {}^3 kept {} of {} bricks ({:.1f} %)\n", n, kept, total, 100.0 * kept / static_cast<double>(total));
    report["fusion_kept_bricks"][std::to_string(n)] = {{"kept", kept}, {"total", total}};
  }
  if (!o.skip_robot) bench_robot_and_sim(context, 5, report);
  if (!o.skip_discovery) bench_discovery(context, 10, report);
  if (!o.skip_learning) bench_learning(context, 10, report);
  if (o.json) {
    io::write_text_atomic(*o.json, report.dump(2) + "\n");
    fmt::print("wrote {}\n", o.json->string());
  }
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("bench", "GPU time per operator (median/min/max over repeated runs)");
  cmd->add_option("--runs", o->runs, "Measured runs (at least 20)")->capture_default_str()->check(CLI::Range(20, 100000));
  cmd->add_option("--warmup", o->warmup, "Unmeasured warm-up runs")->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--dataset", o->dataset, "Use the first frame of this frame-folder data set");
  cmd->add_option("--json", o->json, "Also write the numbers to this JSON file");
  cmd->add_option("--resolutions", o->resolutions, "TSDF resolutions to measure fusion, ray casting and tracking at")
      ->capture_default_str()
      ->delimiter(',');
  cmd->add_flag("--skip-robot", o->skip_robot, "Leave out IK and the simulated camera");
  cmd->add_flag("--skip-learning", o->skip_learning,
                "Leave out the learning stage (the scene and 1, 2, 4, 8 objects per watched frame)");
  cmd->add_flag("--skip-discovery", o->skip_discovery,
                "Leave out appearance discovery (spectral on 10 frames, Felzenszwalb per frame)");
  cmd->callback([o] { run(*o); });
}

}  // namespace slamm::app
