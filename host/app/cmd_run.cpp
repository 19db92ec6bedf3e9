// `slamm run --out OUT [--scene FILE] [--explore-frames N] [--discovery-frames K] [--resolution N]`:
// the whole loop on the simulated robot (host/pipeline/run_job.h).
#include <memory>

#include "host/app/commands.h"
#include "host/core/interrupt.h"
#include "host/pipeline/run_job.h"

namespace slamm::app {

void add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "The whole loop: explore, discover, poke, verify (simulated robot)");
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--scene", o->scene, "Scene file (default: the embedded table-top scene)");
  cmd->add_option("--explore-frames", o->explore_frames, "Frames of head panning over the table")->capture_default_str();
  cmd->add_option("--discovery-frames", o->discovery_frames, "K: exploration frames that discovery uses")
      ->capture_default_str();
  cmd->add_option("--resolution", o->resolution, "Voxels per side of the scene's TSDF")->capture_default_str();
  cmd->add_flag("--grasp", o->grasp,
                "After the pokes, grasp the narrowest verified object and turn it in front of the camera (experimental)");
  cmd->callback([o] {
    catch_interrupts();  // the loop stops between frames (run_loop checks), never mid-write
    run_loop(*o);
  });
}

}  // namespace slamm::app
