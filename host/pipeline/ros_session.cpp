#include "host/pipeline/ros_session.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "host/io/ros_camera.h"
#include "host/pipeline/command_queue.h"
#include "host/sim/head_camera.h"
#include "robot/hardware/scene_safety.h"
#include "robot/ros/ros_node.h"
#include "robot/ros/ros_robot.h"
#include "robot/ros/run_status_publisher.h"

namespace slamm {
namespace {

constexpr double kHeadWaitS = 10;     // a head step that has not ended by then: the robot is gone
constexpr double kFrameSliceS = 0.1;  // how often a wait for a frame looks at the robot

ros1::RosRobotOptions robot_options(const sim::Scene& workspace, const RosSessionOptions& o) {
  ros1::RosRobotOptions r;
  r.limits = hardware::scene_safety_limits(workspace);
  r.watchdog_s = o.watchdog_s;
  return r;
}

// Joins the graph before any ROS member is built.
const sim::Scene& joined(const sim::Scene& workspace) {
  ros1::join_ros_graph("slamm_run");
  return workspace;
}

}  // namespace

struct RosSession::Impl {
  Impl(const sim::Scene& workspace, const RosSessionOptions& o)
      : scene(joined(workspace)),
        options(o),
        robot(robot::baxter_model(), robot_options(scene, o)),
        camera(o.topics, 30),
        commands(robot, scene) {}

  // Stop-and-go exploration: the head to the next angle of the sweep; the time it stopped.
  double explore_step() {
    const int n = options.explore_frames;
    const double a = options.explore_amplitude;
    const double angle = n > 1 ? -a + 2 * a * index / (n - 1) : 0.0;
    hardware::CommandResult r = robot.head_pan(angle);
    if (r.ok()) r = robot.wait(kHeadWaitS);
    if (!r.ok()) {
      throw SessionLost(fmt::format("exploring: the head did not turn to {:.2f} rad: {}: {}", angle,
                                    hardware::to_string(r.error), r.detail));
    }
    return ros1::ros_time_now();
  }

  // A command that ended because the robot is gone (RosRobot's watchdog) ends the session.
  void check_robot() {
    if (const auto r = commands.check_finished(index); r && r->error == hardware::CommandError::backend_failure) {
      throw SessionLost(fmt::format("the robot failed: {}", r->detail));
    }
  }

  // The newest frame not seen yet, captured at `not_before` or later. Waits in short slices so
  // that a robot that dies meanwhile is reported as that, not as a camera that went quiet.
  io::RgbdFrame next_frame(double not_before) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    auto last_frame = t0;
    for (;;) {
      check_robot();
      std::optional<io::RgbdFrame> f = camera.next(kFrameSliceS);
      if (!f) {
        if (std::chrono::duration<double>(Clock::now() - last_frame).count() >= options.frame_timeout_s) {
          throw SessionLost(fmt::format("no frame on {} for {:.0f} s", options.topics.rgb, options.frame_timeout_s));
        }
        continue;
      }
      last_frame = Clock::now();
      if (f->timestamp >= not_before) {
        wait_ms += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        return std::move(*f);
      }
    }
  }

  bool step(const std::function<void(const SimRecord&)>& sink) {
    const bool exploring = index < options.explore_frames;
    const double not_before = exploring ? explore_step() : 0;
    if (!exploring) commands.drive(index);
    io::RgbdFrame f = next_frame(not_before);
    const hardware::JointState js = robot.joint_state_at(f.timestamp);
    frame.intrinsics = camera.intrinsics();
    frame.T_world_camera = head_camera_pose(scene, robot.model().head(), js.position.head_pan);
    frame.depth_mm = std::move(f.depth);
    frame.rgba = std::move(f.rgba);
    // The sensor's depth in metres too (discovery reads it), as the simulator's frames carry it.
    if (frame.depth.width != frame.depth_mm.width || frame.depth.height != frame.depth_mm.height) {
      frame.depth = Image<float>(frame.depth_mm.width, frame.depth_mm.height);  // once: the buffer is reused
    }
    for (std::size_t p = 0; p < frame.depth.size(); ++p) frame.depth.pixels[p] = 0.001f * frame.depth_mm.pixels[p];
    joints = js.position;
    sink(SimRecord{index, f.timestamp, &frame, &joints, nullptr});
    check_robot();
    ++index;
    return true;
  }

  sim::Scene scene;
  RosSessionOptions options;
  ros1::RosRobot robot;
  io::RosCamera camera;
  CommandQueue commands;
  ros1::RunStatusPublisher publisher;
  SimFrame frame;
  robot::RobotState joints;
  int index = 0;
  double wait_ms = 0;
};

RosSession::RosSession(const sim::Scene& workspace, const RosSessionOptions& options)
    : impl_(std::make_unique<Impl>(workspace, options)) {}
RosSession::~RosSession() = default;

const Intrinsics& RosSession::intrinsics() const { return impl_->camera.intrinsics(); }
const robot::RobotModel& RosSession::robot_model() const { return impl_->robot.model(); }
const sim::Scene& RosSession::scene() const { return impl_->scene; }
bool RosSession::step(const std::function<void(const SimRecord&)>& sink) { return impl_->step(sink); }

void RosSession::manipulate(const planning::ObjectEstimate& target, std::vector<planning::ObjectEstimate> obstacles,
                            Manipulation kind, const planning::GraspRequest& grasp) {
  const bool grasping = kind == Manipulation::grasp;
  impl_->commands.plan_perceived(target, std::move(obstacles), {.allow_grasp = grasping, .grasp_only = grasping, .grasp = grasp});
}

void RosSession::look(double head_pan) { impl_->commands.head(head_pan); }

bool RosSession::idle() const { return impl_->index >= impl_->options.explore_frames && impl_->commands.idle(); }

const std::optional<std::string>& RosSession::last_plan_failure() const { return impl_->commands.last_plan_failure(); }
const std::optional<std::string>& RosSession::last_execution_failure() const {
  return impl_->commands.last_execution_failure();
}
const std::optional<std::string>& RosSession::dropped() const { return impl_->commands.dropped(); }
std::optional<robot::Side> RosSession::holding() const { return impl_->commands.holding(); }

std::string RosSession::frame_source_note() const {
  return fmt::format("camera wait {:.0f} ms", impl_->wait_ms / std::max(impl_->index, 1));
}

void RosSession::report_status(const std::string& json) { impl_->publisher.status(json); }

void RosSession::report_object(int id, const Pose& world_from_object) {
  impl_->publisher.transform(fmt::format("object_{:02d}", id), impl_->scene.T_world_torso.inverse() * world_from_object);
}

}  // namespace slamm
