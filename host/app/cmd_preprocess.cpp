// `slamm preprocess --dataset DIR --out OUT`: runs the GPU preprocess stage on frames of a
// frame-folder data set and writes what a person checks: per pyramid level the filtered depth
// (false colour), the normal map and the intensity, as PNGs.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <memory>

#include "engine/context.h"
#include "engine/stream.h"
#include "host/app/commands.h"
#include "host/core/input_error.h"
#include "host/io/frame_folder.h"
#include "host/io/image_io.h"
#include "host/io/preview_images.h"
#include "host/slam/preprocess_readback.h"
#include "host/slam/preprocessor.h"

namespace slamm::app {
namespace {

struct Options {
  std::filesystem::path dataset;
  std::filesystem::path out;
  std::size_t first = 0;
  std::size_t count = 1;
  PreprocessParams params;
};

double valid_fraction(const Image<glm::vec4>& map) {
  const auto n = std::count_if(map.pixels.begin(), map.pixels.end(), [](const glm::vec4& v) { return v.w > 0; });
  return static_cast<double>(n) / static_cast<double>(map.size());
}

void run(const Options& o) {
  const io::FrameFolder folder(o.dataset);
  if (o.first >= folder.size()) {
    throw InputError(o.dataset, fmt::format("--first {} but the data set has {} frames", o.first, folder.size()));
  }
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) throw InputError(o.out, "cannot create the output folder");

  engine::Context context;
  Preprocessor pre(context, folder.intrinsics(), o.params);
  engine::Stream stream(context);
  const std::size_t last = std::min(folder.size(), o.first + o.count);
  for (std::size_t i = o.first; i < last; ++i) {
    const auto frame = folder.load(i);
    pre.upload(frame.depth, frame.rgba);
    stream.begin();
    pre.record(stream);
    stream.submit_and_wait();
    double gpu_ms = 0;
    for (const auto& t : stream.timings()) gpu_ms += t.ms;

    const auto result = read_back(context, pre);
    for (std::size_t l = 0; l < result.levels.size(); ++l) {
      const auto& level = result.levels[l];
      const auto name = [&](const char* what) { return o.out / fmt::format("{}_{}_L{}.png", frame.id, what, l); };
      io::write_image_atomic(name("depth"), io::depth_preview(level.depth, o.params.min_depth, 4.0f));
      io::write_image_atomic(name("normal"), io::normal_preview(level.normal));
      io::write_image_atomic(name("intensity"), io::intensity_preview(level.intensity));
      fmt::print("frame {} level {}: {}x{}, valid vertices {:.1f} %, valid normals {:.1f} %\n", frame.id, l,
                 level.depth.width, level.depth.height, 100 * valid_fraction(level.vertex),
                 100 * valid_fraction(level.normal));
    }
    fmt::print("frame {}: GPU {:.2f} ms on {}\n", frame.id, gpu_ms, context.info().name);
  }
  fmt::print("wrote {} frame(s) of previews to {}\n", last - o.first, o.out.string());
}

}  // namespace

void add_preprocess_command(CLI::App& app) {
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("preprocess", "Depth preprocessing of a frame-folder data set, with PNG previews");
  cmd->add_option("--dataset", o->dataset, "Frame-folder data set (camera-intrinsics.txt, frame-*.png)")->required();
  cmd->add_option("--out", o->out, "Output folder for the PNGs")->required();
  cmd->add_option("--first", o->first, "Index of the first frame")->capture_default_str();
  cmd->add_option("--count", o->count, "Number of frames")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--depth-scale", o->params.depth_scale, "Metres per raw depth unit")->capture_default_str();
  cmd->add_option("--sigma-space", o->params.sigma_space, "Bilateral spatial sigma (pixels)")->capture_default_str();
  cmd->add_option("--sigma-range", o->params.sigma_range, "Bilateral range sigma (metres)")->capture_default_str();
  cmd->callback([o] { run(*o); });
}

}  // namespace slamm::app
