// `slamm discover --dataset DIR --out OUT [--method spectral|fh|gbh|all] [--frames K] [--first F]
// [--stride S]`: appearance-based object discovery on K frames of a data set, scored against the
// ground-truth masks where it has them (host/pipeline/discover_job.h).
#include <map>
#include <memory>
#include <string>

#include "host/app/commands.h"
#include "host/pipeline/discover_job.h"

namespace slamm::app {

void add_discover_command(CLI::App& app) {
  auto o = std::make_shared<DiscoverOptions>();
  auto* cmd = app.add_subcommand("discover", "Propose objects from appearance (segments standing on the table); "
                                             "write candidates, metrics, segment pictures and the precision/recall plot");
  cmd->add_option("--dataset", o->dataset, "Frame-folder or TUM RGB-D data set")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  // Names, counts and the frame range are checked by run_discover, so that a bad value is one
  // line naming the flag like every other input error.
  cmd->add_option("--method", o->method, "spectral (alias ssc), fh (alias egbis), gbh, or all")->capture_default_str();
  cmd->add_option("--frames", o->frames.count, "Number of frames K")->capture_default_str();
  cmd->add_option("--first", o->frames.first, "Index of the first frame in the data set")->capture_default_str();
  cmd->add_option("--stride", o->frames.stride, "Take every S-th frame")->capture_default_str();
  cmd->add_option("--overlays", o->overlays,
                  "Frames with a segments PNG (OUT/segments/<method>_<frame>.png) per method, spread evenly; "
                  "-1: every frame")
      ->capture_default_str();
  cmd->add_option("--format", o->format, "auto, frames, tum or bag")
      ->transform(CLI::CheckedTransformer(io::dataset_format_names(), CLI::ignore_case));
  cmd->add_option("--depth-scale", o->depth_scale, "Metres per raw depth unit (default: 0.001 frames, 1/5000 TUM)")
      ->check(CLI::PositiveNumber);
  cmd->callback([o] { run_discover(*o); });
}

}  // namespace slamm::app
