#include "host/pipeline/sim_ros_job.h"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <memory>

#include "engine/context.h"
#include "host/core/input_error.h"
#include "host/core/interrupt.h"
#include "host/pipeline/sim_frame_view.h"
#include "host/sim/scene_renderer.h"
#include "robot/hardware/sim_robot.h"
#include "robot/ros/rgbd_publisher.h"
#include "robot/ros/ros_node.h"
#include "robot/ros/sim_baxter_node.h"
#include "robot/sim/scene_parser.h"

namespace slamm {
namespace {

// The head camera: rendered from the world's state, published as one RGB-D frame.
class CameraLoop {
 public:
  CameraLoop(const sim::Scene& scene, const hardware::SimRobot& robot, const ros1::RgbdTopics& topics)
      : robot_(robot), renderer_(context_, scene, robot.model()), publisher_(topics), period_(1.0 / scene.camera.fps) {}

  // Publishes a frame when one is due on the simulated clock and someone listens.
  void tick() {
    if (robot_.time() + 1e-9 < next_) return;
    next_ += period_;
    if (publisher_.subscribers() == 0) return;
    SimState state;
    state.object_poses = robot_.world().object_poses();
    state.robot = robot_.world().robot_positions();
    state.frame_index = frames_;
    const SimFrame f = renderer_.render(state);
    publisher_.publish(rgbd_view(f, 0));
    ++frames_;
  }
  std::uint32_t frames() const { return frames_; }

 private:
  engine::Context context_;
  const hardware::SimRobot& robot_;
  SceneRenderer renderer_;
  ros1::RgbdPublisher publisher_;
  double period_, next_ = 0;
  std::uint32_t frames_ = 0;
};

}  // namespace

void run_sim_ros(const SimRosOptions& o) {
  if (!(o.duration_s >= 0)) throw InputError("--duration", "must be a number of seconds >= 0");
  const sim::Scene scene = o.scene ? sim::load_scene(*o.scene) : sim::default_scene();
  hardware::SimRobot robot(scene);
  ros1::join_ros_graph("slamm_sim");
  ros1::SimBaxterNode node(robot);
  std::unique_ptr<CameraLoop> camera;
  if (o.camera) camera = std::make_unique<CameraLoop>(scene, robot, o.topics);
  catch_interrupts();
  fmt::print("slamm sim --ros: a simulated Baxter on {} ({}), camera {}\n", ros1::ros_master_uri(),
             scene.source, o.camera ? o.topics.rgb + " at " + fmt::format("{:g}", scene.camera.fps) + " Hz" : "off");
  std::fflush(stdout);
  const auto start = std::chrono::steady_clock::now();
  node.run_in_real_time(
      [&] { return !interrupted() && (o.duration_s <= 0 || robot.time() < o.duration_s); },
      [&] {
        if (camera) camera->tick();
      });
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const ros1::SimBaxterNode::Counts c = node.counts();
  fmt::print("slamm sim --ros: {:.1f} s simulated in {:.1f} s; {} camera frames; goals: {} succeeded, {} "
             "aborted, {} rejected, {} cancelled{}\n",
             robot.time(), wall, camera ? camera->frames() : 0u, c.succeeded, c.aborted, c.rejected,
             c.canceled, interrupted() ? " (stopped by a signal)" : "");
}

}  // namespace slamm
