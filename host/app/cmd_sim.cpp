// `slamm sim --out DIR [--scene FILE] [--frames N] [--script explore|poke:NAME|grasp:NAME|demo]`:
// runs the simulated world and records a frame-folder data set with masks, object poses and
// joint states (host/pipeline/sim_job.h).
#include <memory>

#include "host/app/commands.h"
#include "host/pipeline/sim_job.h"

namespace slamm::app {

void add_sim_command(CLI::App& app) {
  auto o = std::make_shared<SimOptions>();
  auto* cmd = app.add_subcommand("sim", "Run the simulated robot and scene; record RGB-D frames, masks, poses, joints");
  cmd->add_option("--scene", o->scene, "Scene file (default: the embedded table-top scene)");
  cmd->add_option("--out", o->out, "Output folder (frame-folder data set)")->required();
  // Checked by run_sim, so that a bad value is one line like every other input error.
  cmd->add_option("--frames", o->frames, "Frames to record at 20 FPS (default: explore 240; plans until done)");
  cmd->add_option("--script", o->script, "explore, poke:NAME, grasp:NAME or demo")->capture_default_str();
  cmd->callback([o] { run_sim(*o); });
}

}  // namespace slamm::app
