#include "host/pipeline/sim_ros_job.h"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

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

// The head camera: the world's state captured when a frame is due, rendered and published on
// a thread of its own. Rendering on lavapipe takes longer than a tick, and the physics must keep
// the wall clock's pace (a real Baxter's trajectories do, and RosRobot's watchdog times them),
// so a camera that cannot keep up drops frames - the newest capture wins - rather than slowing
// the robot. Each frame carries the ROS time of its capture, so that a reader can look up the
// joints it shows (RosRobot::joint_state_at).
class CameraLoop {
 public:
  CameraLoop(const sim::Scene& scene, const hardware::SimRobot& robot, const ros1::RgbdTopics& topics)
      : robot_(robot),
        renderer_(context_, scene, robot.model()),
        publisher_(topics),
        period_(1.0 / scene.camera.fps),
        thread_([this] { render_loop(); }) {}
  ~CameraLoop() {
    {
      std::lock_guard lock(m_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  CameraLoop(const CameraLoop&) = delete;
  CameraLoop& operator=(const CameraLoop&) = delete;

  // Captures the state when a frame is due on the simulated clock and someone listens.
  void tick() {
    if (robot_.time() + 1e-9 < next_) return;
    next_ += period_;
    if (publisher_.subscribers() == 0) return;
    Capture c;
    c.state.object_poses = robot_.world().object_poses();
    c.state.robot = robot_.world().robot_positions();
    c.stamp = ros1::ros_time_now();
    std::lock_guard lock(m_);
    if (!error_.empty()) throw std::runtime_error(error_);
    if (pending_) ++dropped_;
    c.state.frame_index = captured_++;
    pending_ = std::move(c);
    wake_.notify_one();
  }
  std::uint32_t frames() const { return published_; }
  std::uint32_t dropped() const {
    std::lock_guard lock(m_);
    return dropped_;
  }

 private:
  struct Capture {
    SimState state;
    double stamp = 0;
  };

  void render_loop() {
    for (;;) {
      Capture c;
      {
        std::unique_lock lock(m_);
        wake_.wait(lock, [&] { return stop_ || pending_; });
        if (stop_) return;
        c = std::move(*pending_);
        pending_.reset();
      }
      try {
        const SimFrame f = renderer_.render(c.state);
        publisher_.publish(rgbd_view(f, c.stamp));
        ++published_;
      } catch (const std::exception& e) {
        std::lock_guard lock(m_);
        error_ = fmt::format("the simulated camera failed: {}", e.what());
        return;
      }
    }
  }

  engine::Context context_;
  const hardware::SimRobot& robot_;
  SceneRenderer renderer_;
  ros1::RgbdPublisher publisher_;
  double period_, next_ = 0;
  mutable std::mutex m_;
  std::condition_variable wake_;
  std::optional<Capture> pending_;
  bool stop_ = false;
  std::string error_;
  std::uint32_t captured_ = 0, dropped_ = 0;
  std::atomic<std::uint32_t> published_{0};
  std::thread thread_;  // last: starts once everything above exists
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
  fmt::print("slamm sim --ros: {:.1f} s simulated in {:.1f} s; {} camera frames ({} dropped); goals: {} succeeded, {} "
             "aborted, {} rejected, {} cancelled{}\n",
             robot.time(), wall, camera ? camera->frames() : 0u, camera ? camera->dropped() : 0u, c.succeeded, c.aborted, c.rejected,
             c.canceled, interrupted() ? " (stopped by a signal)" : "");
}

}  // namespace slamm
