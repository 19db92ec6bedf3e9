// `slamm run --out OUT [--scene FILE] [--explore-frames N] [--discovery-frames K] [--resolution N]`:
// the whole loop on the simulated robot (host/pipeline/run_job.h).
// `slamm run --out OUT --dataset DIR|FILE.bag` or `--bag FILE [--rgb-topic T --depth-topic T
// --info-topic T]`: the loop on a recorded sequence, no robot (host/pipeline/recorded_run.h).
// `slamm run --ros --out OUT [--scene FILE] [topics] [--watchdog S]`: the loop live, on a Baxter
// and a camera on the ROS graph (host/pipeline/ros_session.h).
#include <memory>

#include "host/app/commands.h"
#include "host/core/input_error.h"
#include "host/core/interrupt.h"
#include "host/pipeline/recorded_run.h"
#include "host/pipeline/run_job.h"

namespace slamm::app {
namespace {

struct RunCommandOptions {
  RunOptions sim;
  std::optional<std::filesystem::path> dataset, bag;
  io::DatasetFormat format = io::DatasetFormat::Auto;
  std::optional<double> depth_scale;
  ros1::RgbdTopics topics;
  std::optional<int> explore_frames;
  bool watchdog_set = false;
};

void run_command(const RunCommandOptions& o) {
  catch_interrupts();  // the loop stops between frames (the jobs check), never mid-write
  if (o.dataset && o.bag) throw InputError("--bag", "give --dataset or --bag, not both");
  if (o.sim.ros && (o.dataset || o.bag)) throw InputError("--ros", "a live run reads no recording: drop --dataset/--bag");
  if (!o.sim.ros && o.watchdog_set) throw InputError("--watchdog", "goes with --ros");
  if (!o.dataset && !o.bag) {
    RunOptions sim = o.sim;
    sim.topics = o.topics;
    if (o.sim.ros) sim.explore_frames = 40;  // stop-and-go: one sweep of the head (ros_session.h)
    if (o.explore_frames) sim.explore_frames = *o.explore_frames;
    run_loop(sim);
    return;
  }
  if (o.sim.scene) throw InputError("--scene", "a recorded run has no scene: --scene goes with the simulated robot");
  if (o.sim.grasp) throw InputError("--grasp", "a recorded run has no robot to grasp with");
  RecordedRunOptions r;
  r.dataset = o.bag ? *o.bag : *o.dataset;
  r.format = o.bag ? io::DatasetFormat::Bag : o.format;
  r.depth_scale = o.depth_scale;
  r.topics = o.topics;
  r.out = o.sim.out;
  if (o.explore_frames) r.explore_frames = *o.explore_frames;
  r.discovery_frames = o.sim.discovery_frames;
  r.resolution = o.sim.resolution;
  run_recorded(r);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto all = std::make_shared<RunCommandOptions>();
  RunOptions* o = &all->sim;
  auto* cmd = app.add_subcommand("run", "The whole loop: explore, discover, poke, verify (simulated robot, or a recorded run)");
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--scene", o->scene, "Scene file (default: the embedded table-top scene)");
  cmd->add_option("--explore-frames", all->explore_frames,
                  "Frames of head panning over the table (default 120); --ros: stop-and-go steps of one sweep "
                  "(default 40); recorded: the first frames, before anything moves (default 60)");
  cmd->add_option("--discovery-frames", o->discovery_frames, "K: exploration frames that discovery uses")
      ->capture_default_str();
  cmd->add_option("--resolution", o->resolution, "Voxels per side of the scene's TSDF")->capture_default_str();
  cmd->add_flag("--grasp", o->grasp,
                "After the pokes, grasp the narrowest verified object and turn it in front of the camera (experimental)");
  cmd->add_flag("!--no-regrasp", o->regrasp,
                "With --grasp: hold the object once, not put it back and grasp it again across the first grip");
  cmd->add_option("--dataset", all->dataset, "A recorded sequence (frame folder, TUM folder or .bag): no robot");
  cmd->add_option("--bag", all->bag, "A recorded rosbag (colour, registered depth, CameraInfo): no robot");
  cmd->add_option("--format", all->format, "With --dataset: auto, frames, tum or bag")
      ->transform(CLI::CheckedTransformer(io::dataset_format_names(), CLI::ignore_case));
  cmd->add_option("--depth-scale", all->depth_scale, "With --dataset: metres per raw depth unit")->check(CLI::PositiveNumber);
  cmd->add_flag("--ros", o->ros,
                "Live: a Baxter (robot/limb/*/follow_joint_trajectory, /robot/joint_states) and an RGB-D camera on "
                "ROS_MASTER_URI; --scene places the robot and the table");
  cmd->add_option("--watchdog", o->watchdog_s, "With --ros: joint states this many seconds old while the robot moves stop the run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str()
      ->each([all](const std::string&) { all->watchdog_set = true; });
  cmd->add_option("--rgb-topic", all->topics.rgb, "The camera's (--ros) or a bag's colour topic")->capture_default_str();
  cmd->add_option("--depth-topic", all->topics.depth, "The camera's or a bag's registered depth topic")->capture_default_str();
  cmd->add_option("--info-topic", all->topics.info, "The camera's or a bag's CameraInfo topic")->capture_default_str();
  cmd->callback([all] { run_command(*all); });
}

}  // namespace slamm::app
