// `slamm fuse --dataset DIR --out OUT`: dense scene SLAM of a recorded sequence.
#include <memory>

#include "host/app/commands.h"
#include "host/pipeline/fuse_job.h"

namespace slamm::app {

void add_fuse_command(CLI::App& app) {
  auto o = std::make_shared<FuseOptions>();
  auto* cmd = app.add_subcommand("fuse", "Track and fuse an RGB-D sequence into a TSDF; export mesh, trajectory, metrics");
  cmd->add_option("--dataset", o->dataset, "Frame-folder or TUM RGB-D data set")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--resolution", o->resolution, "Voxels per side (multiple of 8, up to 512)")
      ->capture_default_str()
      ->check(CLI::Range(8, 1024));
  cmd->add_option("--volume-size", o->volume_size, "Volume side in metres (default: fit the first frame)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-frames", o->max_frames, "Process at most this many frames")->check(CLI::PositiveNumber);
  cmd->add_option("--format", o->format, "auto, frames, tum or bag")->transform(CLI::CheckedTransformer(io::dataset_format_names(), CLI::ignore_case));
  cmd->add_option("--depth-scale", o->depth_scale, "Metres per raw depth unit (default: 0.001 frames, 1/5000 TUM)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--photometric-weight", o->photometric_weight,
                  "Weight of the RGB term against the point-to-plane term in tracking (0 = depth only)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--raycast-every", o->raycast_every, "Write OUT/raycast/NNNNNN.png every N frames")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--icp-iterations", o->icp_iterations,
                  "Gauss-Newton iterations per pyramid level, fine to coarse (0 skips a level; default 10,5,4)")
      ->delimiter(',');
  cmd->add_option("--reference-level", o->reference_level,
                  "Pyramid level the model is ray cast at for tracking, coarser ones derived (default 0; 1 casts a "
                  "quarter of the rays)")
      ->check(CLI::Range(0, 2));
  cmd->add_option("--truncation", o->truncation_voxels, "TSDF truncation distance mu in voxels")
      ->check(CLI::Range(1.0, 64.0));
  cmd->add_flag("--ground-truth-poses", o->ground_truth_poses,
                "Fuse at the data set's poses; tracking still runs (from the previous pose) and is logged with -v");
  cmd->callback([o] { run_fuse(*o); });
}

}  // namespace slamm::app
