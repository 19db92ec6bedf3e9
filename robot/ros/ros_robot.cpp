#include "robot/ros/ros_robot.h"

#include <actionlib/client/simple_action_client.h>
#include <baxter_core_msgs/EndEffectorCommand.h>
#include <baxter_core_msgs/HeadPanCommand.h>
#include <baxter_core_msgs/JointCommand.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <fmt/format.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>

#include "robot/ros/baxter_wire.h"
#include "robot/ros/joint_messages.h"

namespace slamm::ros1 {
namespace {

using hardware::CommandError;
using hardware::CommandKind;
using hardware::CommandResult;
using hardware::CommandStatus;
using robot::Side;
using Client = actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction>;
using Goal = control_msgs::FollowJointTrajectoryGoal;
using Result = control_msgs::FollowJointTrajectoryResult;

constexpr Side kSides[2] = {Side::left, Side::right};
constexpr double kTickS = 0.01;  // 100 Hz: JointCommand streaming rate and watchdog period

// How a gripper or head command is judged done from the joint states alone.
constexpr double kFingerMoveM = 2e-4;     // finger motion that counts as moving
constexpr double kFingerSettleS = 0.3;    // still this long after moving: done
constexpr double kFingerNoMoveS = 1.0;    // never moved in this long: already there, or blocked
constexpr double kFingerTimeoutS = 5.0;
constexpr double kHistoryS = 2.0;  // joint states kept for joint_state_at
constexpr double kPanTolerance = 0.01;    // rad (tighter than baxter_interface's 0.14: the
                                          // camera's pose comes from this joint)
constexpr double kPanStill = 0.05;        // rad/s
constexpr double kPanMinSpeed = 0.3;      // rad/s, for the head's deadline
constexpr double kStreamGoalTolerance = 0.01;  // rad, the streamed trajectory's end

double seconds_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

const robot::JointVector& arm_q(const robot::RobotState& s, Side side) {
  return side == Side::left ? s.left : s.right;
}

// An action's end as the hardware contract's result.
CommandResult to_result(Side side, const actionlib::SimpleClientGoalState& state, const Result* r) {
  using S = actionlib::SimpleClientGoalState;
  const std::string arm = fmt::format("the {} arm's trajectory goal", side_name(side));
  const std::string text = r && !r->error_string.empty() ? r->error_string : state.getText();
  switch (state.state_) {
    case S::SUCCEEDED:
      return CommandResult::success();
    case S::ABORTED:
      if (r && r->error_code == Result::PATH_TOLERANCE_VIOLATED)
        return CommandResult::failure(CommandError::tracking_error, arm + " was aborted: " + text);
      if (r && r->error_code == Result::GOAL_TOLERANCE_VIOLATED)
        return CommandResult::failure(CommandError::goal_not_reached, arm + " was aborted: " + text);
      return CommandResult::failure(CommandError::backend_failure,
                                    fmt::format("{} was aborted (error code {}): {}", arm,
                                                r ? r->error_code : 0, text));
    case S::PREEMPTED:
    case S::RECALLED:
      return CommandResult::failure(CommandError::stopped, arm + " was cancelled by the robot: " + text);
    case S::REJECTED:
      return CommandResult::failure(CommandError::backend_failure, arm + " was rejected: " + text);
    default:
      return CommandResult::failure(CommandError::backend_failure,
                                    arm + " ended as " + state.toString() + ": " + text);
  }
}

}  // namespace

struct RosRobot::Wire {
  const robot::RobotModel& model;
  RosRobotOptions options;
  ros::CallbackQueue queue;
  ros::NodeHandle nh;
  ros::Subscriber joint_sub;
  ros::Publisher joint_command_pub[2], gripper_pub[2], head_pub, enable_pub;
  std::unique_ptr<Client> clients[2];
  ros::SteadyTimer timer;
  std::unique_ptr<ros::AsyncSpinner> spinner;
  bool streaming = false;

  // Everything below is shared by the caller's thread and the spinner's; guarded by `m`.
  // Lock order: `m` before an action client's own locks, never the other way round (the
  // spinner runs the clients' callbacks without `m`, and no callback of ours is given to them).
  std::mutex m;
  std::condition_variable changed;
  hardware::JointState state;
  JointStateParts seen;
  double last_arrival = -1;  // seconds_now() of the last message with an arm's joints
  // The last kHistoryS of complete states, oldest first: what the robot looked like when a
  // camera frame was taken (joint_state_at).
  std::deque<hardware::JointState> history;
  std::string bad_message;   // why the last rejected joint state message was rejected

  CommandStatus status;
  double started = 0, duration = 0;
  bool goal_sent[2] = {false, false};
  std::optional<hardware::ArmSpline> splines[2];  // streaming: the motion being streamed
  robot::JointVector goal_q[2];
  Side side = Side::left;                         // gripper
  double target = 0, last_value = 0, last_move = 0;
  bool moved = false;
  unsigned sequence = 0;

  Wire(const robot::RobotModel& robot_model, const RosRobotOptions& o) : model(robot_model), options(o) {
    nh.setCallbackQueue(&queue);
  }

  bool complete() const {
    return seen.arms[0] && seen.arms[1] && seen.head && seen.grippers[0] && seen.grippers[1];
  }

  void on_joint_state(const sensor_msgs::JointState& msg) {
    std::lock_guard lock(m);
    JointStateParts parts;
    std::string why;
    if (!merge_joint_state(model, msg, state, parts, why)) {
      bad_message = why;
      return;
    }
    for (int k = 0; k < 2; ++k) {
      seen.arms[k] = seen.arms[k] || parts.arms[k];
      seen.grippers[k] = seen.grippers[k] || parts.grippers[k];
    }
    seen.head = seen.head || parts.head;
    state.time = msg.header.stamp.toSec();
    if (parts.arms[0] || parts.arms[1]) last_arrival = seconds_now();
    if (complete()) {
      if (!history.empty() && state.time < history.back().time) history.clear();  // the clock went back
      history.push_back(state);
      while (history.size() > 2 && history.back().time - history.front().time > kHistoryS) history.pop_front();
    }
  }

  void publish_arm_position(Side s, const robot::JointVector& q) {
    baxter_core_msgs::JointCommand c;
    c.mode = baxter_core_msgs::JointCommand::POSITION_MODE;
    const robot::ArmModel& arm = model.arm(s);
    for (int i = 0; i < robot::kArmDof; ++i) {
      c.names.push_back(joint_name(arm, i));
      c.command.push_back(q[i]);
    }
    joint_command_pub[static_cast<int>(s)].publish(c);
  }

  void publish_head(double angle) {
    baxter_core_msgs::HeadPanCommand c;
    c.target = static_cast<float>(angle);
    c.speed_ratio = 1.0f;
    c.enable_pan_request = baxter_core_msgs::HeadPanCommand::REQUEST_PAN_VOID;
    head_pub.publish(c);
  }

  void finish(CommandResult r) {
    status.state = CommandStatus::State::finished;
    status.result = std::move(r);
    for (auto& s : splines) s.reset();
    changed.notify_all();
  }

  // Halts what runs: cancels the goals still out, tells both arms (and the head) to hold where
  // they were last seen. Under `m`.
  void hold() {
    for (int k = 0; k < 2; ++k) {
      if (goal_sent[k] && clients[k] && !clients[k]->getState().isDone()) clients[k]->cancelGoal();
      goal_sent[k] = false;
    }
    for (Side s : kSides) publish_arm_position(s, arm_q(state.position, s));
    if (status.running() && status.kind == CommandKind::head_pan) publish_head(state.position.head_pan);
  }

  // The spinner's 100 Hz tick: streams, watches, and ends commands. Under `m`.
  void tick() {
    if (!status.running()) return;
    const double now = seconds_now();
    if (now - last_arrival > options.watchdog_s) {
      hold();
      finish(CommandResult::failure(
          CommandError::backend_failure,
          fmt::format("no joint states on {} for {:.2f} s while a {} command ran (is the robot's "
                      "node alive?): the arms were told to hold and the command ended",
                      kJointStatesTopic, now - last_arrival, to_string(status.kind))));
      return;
    }
    switch (status.kind) {
      case CommandKind::trajectory: return streaming ? tick_stream(now) : tick_action(now);
      case CommandKind::gripper: return tick_gripper(now);
      case CommandKind::head_pan: return tick_head(now);
      case CommandKind::none: return;
    }
  }

  void tick_action(double now) {
    bool all_done = true;
    for (int k = 0; k < 2; ++k) {
      if (!goal_sent[k]) continue;
      const actionlib::SimpleClientGoalState s = clients[k]->getState();
      if (!s.isDone()) {
        all_done = false;
        continue;
      }
      CommandResult r = to_result(kSides[k], s, clients[k]->getResult().get());
      goal_sent[k] = false;
      if (!r.ok()) {
        hold();  // the other arm's goal, if any, stops too
        finish(std::move(r));
        return;
      }
    }
    if (all_done) return finish(CommandResult::success());
    if (now > started + duration + options.goal_slack_s) {
      hold();
      finish(CommandResult::failure(
          CommandError::backend_failure,
          fmt::format("the trajectory goal timed out: not done {:.1f} s after its last waypoint "
                      "({:.1f} s); cancelled, the arms told to hold",
                      now - started - duration, duration)));
    }
  }

  void tick_stream(double now) {
    const double t = now - started;
    bool at_goal = true;
    for (int k = 0; k < 2; ++k) {
      if (!splines[k]) continue;
      publish_arm_position(kSides[k], splines[k]->at(t).q);
      const double err = (arm_q(state.position, kSides[k]) - goal_q[k]).cwiseAbs().maxCoeff();
      at_goal = at_goal && err < kStreamGoalTolerance;
    }
    if (t < duration) return;
    if (at_goal) return finish(CommandResult::success());
    if (t > duration + options.goal_slack_s) {
      finish(CommandResult::failure(
          CommandError::goal_not_reached,
          fmt::format("the streamed trajectory's goal was not reached {:.1f} s after its end",
                      options.goal_slack_s)));
    }
  }

  void tick_gripper(double now) {
    const double q = state.position.gripper[static_cast<std::size_t>(side)];
    if (std::abs(q - last_value) > kFingerMoveM) {
      last_value = q;
      last_move = now;
      moved = true;
    }
    const double still = now - last_move;
    if ((moved && still > kFingerSettleS) || (!moved && still > kFingerNoMoveS))
      return finish(CommandResult::success());
    if (now - started > kFingerTimeoutS) {
      finish(CommandResult::failure(CommandError::goal_not_reached,
                                    fmt::format("the {} gripper did not settle within {:.0f} s",
                                                side_name(side), kFingerTimeoutS)));
    }
  }

  void tick_head(double now) {
    if (std::abs(state.position.head_pan - target) < kPanTolerance &&
        std::abs(state.velocity.head_pan) < kPanStill)
      return finish(CommandResult::success());
    if (now - started > duration) {
      finish(CommandResult::failure(
          CommandError::goal_not_reached,
          fmt::format("the head is at {:.3f} rad, not {:.3f}, after {:.1f} s",
                      state.position.head_pan, target, duration)));
    }
  }

  void begin(CommandKind kind) {
    status = {CommandStatus::State::running, kind, CommandResult::success()};
    started = seconds_now();
  }
};

RosRobot::RosRobot(robot::RobotModel model, const RosRobotOptions& options)
    : RobotInterface(std::move(model), options.limits) {
  if (!ros::isInitialized()) throw std::runtime_error("RosRobot: join_ros_graph() was not called");
  wire_ = std::make_unique<Wire>(this->model(), options);
  Wire& w = *wire_;
  w.joint_sub = w.nh.subscribe(kJointStatesTopic, 10, &Wire::on_joint_state, &w,
                               ros::TransportHints().tcpNoDelay());
  for (Side s : kSides) {
    const int k = static_cast<int>(s);
    w.joint_command_pub[k] = w.nh.advertise<baxter_core_msgs::JointCommand>(joint_command_topic(s), 10);
    w.gripper_pub[k] = w.nh.advertise<baxter_core_msgs::EndEffectorCommand>(gripper_command_topic(s), 10);
  }
  w.head_pub = w.nh.advertise<baxter_core_msgs::HeadPanCommand>(kHeadPanTopic, 10);
  w.enable_pub = w.nh.advertise<std_msgs::Bool>(kSuperEnableTopic, 1, /*latch=*/true);
  w.spinner = std::make_unique<ros::AsyncSpinner>(1, &w.queue);
  w.spinner->start();

  const double until = seconds_now() + options.connect_timeout_s;
  {
    std::unique_lock lock(w.m);
    while (!w.complete() && seconds_now() < until) {
      lock.unlock();
      ros::WallDuration(0.02).sleep();
      lock.lock();
    }
    if (!w.complete()) {
      throw std::runtime_error(fmt::format(
          "no complete joint states on {} within {:.0f} s (master {}){}", kJointStatesTopic,
          options.connect_timeout_s, ros::master::getURI(),
          w.bad_message.empty() ? "" : "; a message was rejected: " + w.bad_message));
    }
  }
  w.streaming = options.stream_joint_commands;
  if (!w.streaming) {
    for (Side s : kSides) {
      auto& client = w.clients[static_cast<int>(s)];
      client = std::make_unique<Client>(w.nh, trajectory_action(s), /*spin_thread=*/false);
      const double left = std::max(0.1, until - seconds_now());
      if (!client->waitForServer(ros::Duration(left))) {
        ROS_WARN_STREAM("slamm: no action server at " << trajectory_action(s)
                        << "; streaming JointCommand at 100 Hz instead");
        w.streaming = true;
      }
    }
  }
  std_msgs::Bool enable;
  enable.data = true;
  w.enable_pub.publish(enable);
  w.timer = w.nh.createSteadyTimer(ros::WallDuration(kTickS), [&w](const ros::SteadyTimerEvent&) {
    std::lock_guard lock(w.m);
    w.tick();
  });
}

RosRobot::~RosRobot() {
  // The spinner first: no callback may run while the clients and subscribers go.
  wire_->timer.stop();
  wire_->spinner->stop();
}

bool RosRobot::uses_trajectory_action() const { return !wire_->streaming; }

hardware::JointState RosRobot::read_joint_state() {
  std::lock_guard lock(wire_->m);
  return wire_->state;
}

hardware::JointState RosRobot::joint_state_at(double stamp) {
  std::lock_guard lock(wire_->m);
  const std::deque<hardware::JointState>& h = wire_->history;
  if (h.empty() || stamp >= h.back().time) return wire_->state;
  if (stamp <= h.front().time) return h.front();
  const auto after = std::lower_bound(h.begin(), h.end(), stamp,
                                      [](const hardware::JointState& s, double t) { return s.time < t; });
  const hardware::JointState& b = *after;
  const hardware::JointState& a = *(after - 1);
  const double f = b.time > a.time ? (stamp - a.time) / (b.time - a.time) : 1.0;
  hardware::JointState out = b;
  out.time = stamp;
  out.position = robot::interpolate(a.position, b.position, f);
  return out;
}

CommandResult RosRobot::start_trajectory(const hardware::JointTrajectory& trajectory) {
  Wire& w = *wire_;
  std::lock_guard lock(w.m);
  w.begin(CommandKind::trajectory);
  w.duration = trajectory.duration();
  if (w.streaming) {
    for (Side s : kSides) {
      const int k = static_cast<int>(s);
      if (trajectory.arm(s).empty()) continue;
      w.splines[k].emplace(trajectory.arm(s), arm_q(w.state.position, s));
      w.goal_q[k] = trajectory.arm(s).back().q;
    }
    return CommandResult::success();
  }
  const ros::Time stamp = ros::Time::now() + ros::Duration(w.options.start_delay_s);
  w.started += w.options.start_delay_s;
  for (Side s : kSides) {
    const int k = static_cast<int>(s);
    if (trajectory.arm(s).empty()) continue;
    if (!w.clients[k]->isServerConnected()) {
      w.hold();
      w.finish(CommandResult::failure(CommandError::backend_failure,
                                      "the action server " + trajectory_action(s) + " is gone"));
      return w.status.result;
    }
    Goal goal;
    goal.trajectory = arm_trajectory_to_ros(model().arm(s), trajectory.arm(s), arm_q(w.state.position, s));
    goal.trajectory.header.stamp = stamp;
    w.clients[k]->sendGoal(goal);
    w.goal_sent[k] = true;
  }
  return CommandResult::success();
}

CommandResult RosRobot::start_gripper(Side side, hardware::GripperAction action) {
  Wire& w = *wire_;
  std::lock_guard lock(w.m);
  w.begin(CommandKind::gripper);
  w.side = side;
  w.last_value = w.state.position.gripper[static_cast<std::size_t>(side)];
  w.last_move = w.started;
  w.moved = false;
  baxter_core_msgs::EndEffectorCommand c;
  c.id = kElectricGripperId;
  c.command = action == hardware::GripperAction::close ? baxter_core_msgs::EndEffectorCommand::CMD_GRIP
                                                       : baxter_core_msgs::EndEffectorCommand::CMD_RELEASE;
  c.sender = "slamm";
  c.sequence = ++w.sequence;
  w.gripper_pub[static_cast<int>(side)].publish(c);
  return CommandResult::success();
}

CommandResult RosRobot::start_head_pan(double angle) {
  Wire& w = *wire_;
  std::lock_guard lock(w.m);
  w.begin(CommandKind::head_pan);
  w.target = angle;
  w.duration = std::abs(angle - w.state.position.head_pan) / kPanMinSpeed + 3.0;
  w.publish_head(angle);
  return CommandResult::success();
}

CommandStatus RosRobot::command_status() {
  std::lock_guard lock(wire_->m);
  return wire_->status;
}

CommandResult RosRobot::wait_for_command(double timeout_s) {
  Wire& w = *wire_;
  std::unique_lock lock(w.m);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  w.changed.wait_until(lock, until, [&] { return !w.status.running(); });
  if (w.status.running()) {
    return CommandResult::failure(CommandError::timeout,
                                  std::string(to_string(w.status.kind)) + " still running");
  }
  return w.status.result;
}

void RosRobot::halt() {
  Wire& w = *wire_;
  std::lock_guard lock(w.m);
  w.hold();
  if (w.status.running()) w.finish(CommandResult::failure(CommandError::stopped, "stop() was called"));
}

}  // namespace slamm::ros1
