// `slamm bench`: GPU time of every preprocess operator at 640x480, over >= 20 runs after
// warm-up, from the engine's timestamp queries. Prints median/min/max per operator;
// --json FILE writes the same numbers.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "engine/context.h"
#include "engine/stream.h"
#include "host/app/commands.h"
#include "host/core/stats.h"
#include "host/io/atomic_file.h"
#include "host/io/frame_folder.h"
#include "host/slam/preprocessor.h"
#include "host/slam/synthetic_frame.h"

namespace slamm::app {
namespace {

struct Options {
  int runs = 30;
  int warmup = 5;
  std::optional<std::filesystem::path> dataset;
  std::optional<std::filesystem::path> json;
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
  Preprocessor pre(context, k);
  engine::Stream stream(context);
  pre.upload(depth, rgba);
  // Per operator, the GPU ms of each measured run (scopes of one name, e.g. one per pyramid
  // level, are summed within a run).
  std::map<std::string, std::vector<double>> samples;
  for (int run = 0; run < o.warmup + o.runs; ++run) {
    stream.begin();
    pre.record(stream);
    stream.submit_and_wait();
    if (run < o.warmup) continue;
    std::map<std::string, double> per_run;
    double total = 0;
    for (const auto& t : stream.timings()) {
      per_run[t.name] += t.ms;
      total += t.ms;
    }
    per_run["preprocess_total"] = total;
    for (const auto& [name, ms] : per_run) samples[name].push_back(ms);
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
  for (const auto& [name, values] : samples) {
    const Summary s = summarize(values);
    fmt::print("{:<20} {:>10.3f} {:>10.3f} {:>10.3f}\n", name, s.median, s.min, s.max);
    report["operators"][name] = {{"median_ms", s.median}, {"min_ms", s.min}, {"max_ms", s.max},
                                 {"mean_ms", s.mean}, {"count", s.count}};
  }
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
  cmd->callback([o] { run(*o); });
}

}  // namespace slamm::app
