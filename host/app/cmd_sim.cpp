// `slamm sim --out DIR [--out-bag FILE] [--scene FILE] [--frames N] [--script explore|poke:NAME|grasp:NAME|demo]`:
// runs the simulated world and records a frame-folder data set with masks, object poses and
// joint states, and/or a rosbag (host/pipeline/sim_job.h).
// `slamm sim --ros [--scene FILE] [--duration S] [--no-camera]`: the simulated world as a ROS node
// that behaves like a Baxter on the wire, with its head camera (host/pipeline/sim_ros_job.h).
#include <memory>

#include "host/app/commands.h"
#include "host/core/input_error.h"
#include "host/pipeline/sim_job.h"
#if SLAMM_WITH_ROS
#include "host/pipeline/sim_ros_job.h"
#endif

namespace slamm::app {

namespace {

struct SimCommandOptions {
  SimOptions record;
  bool ros = false;
  double duration_s = 0;
  bool no_camera = false;
  std::string rgb_topic, depth_topic, info_topic;
};

void run_sim_command(const SimCommandOptions& o) {
  if (!o.ros) {
    run_sim(o.record);
    return;
  }
#if SLAMM_WITH_ROS
  SimRosOptions r;
  r.scene = o.record.scene;
  r.duration_s = o.duration_s;
  r.camera = !o.no_camera;
  if (!o.rgb_topic.empty()) r.topics.rgb = o.rgb_topic;
  if (!o.depth_topic.empty()) r.topics.depth = o.depth_topic;
  if (!o.info_topic.empty()) r.topics.info = o.info_topic;
  run_sim_ros(r);
#else
  throw InputError("--ros", "this slamm was built without ROS (-DSLAMM_WITH_ROS=OFF)");
#endif
}

}  // namespace

void add_sim_command(CLI::App& app) {
  auto o = std::make_shared<SimCommandOptions>();
  auto* cmd = app.add_subcommand("sim", "Run the simulated robot and scene; record RGB-D frames, masks, poses, joints");
  cmd->add_option("--scene", o->record.scene, "Scene file (default: the embedded table-top scene)");
  cmd->add_option("--out", o->record.out, "Output folder (frame-folder data set)");
  cmd->add_option("--out-bag", o->record.out_bag, "Also (or only) write the frames and joint states as a rosbag");
  // Checked by run_sim, so that a bad value is one line like every other input error.
  cmd->add_option("--frames", o->record.frames, "Frames to record at 20 FPS (default: explore 240; plans until done)");
  cmd->add_option("--script", o->record.script, "explore, poke:NAME, grasp:NAME, demo or demo:NAME")->capture_default_str();
  cmd->add_option("--explore-frames", o->record.explore_frames, "With --script demo: frames of exploring before the pokes (default 240)");
  cmd->add_flag("--hide-robot", o->record.hide_robot,
                "The camera does not see the robot (it still acts): things move with no robot in view");
  cmd->add_flag("--ros", o->ros, "Run as a ROS node that behaves like a Baxter on the wire, with its head camera");
  cmd->add_option("--duration", o->duration_s, "With --ros: simulated seconds to run (default: until SIGINT/SIGTERM)");
  cmd->add_flag("--no-camera", o->no_camera, "With --ros: publish no camera (no GPU needed)");
  cmd->add_option("--rgb-topic", o->rgb_topic, "With --ros: colour topic (default /camera/rgb/image_color)");
  cmd->add_option("--depth-topic", o->depth_topic, "With --ros: depth topic (default /camera/depth_registered/image_raw)");
  cmd->add_option("--info-topic", o->info_topic, "With --ros: CameraInfo topic (default /camera/rgb/camera_info)");
  cmd->callback([o] { run_sim_command(*o); });
}

}  // namespace slamm::app
