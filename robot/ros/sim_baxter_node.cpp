#include "robot/ros/sim_baxter_node.h"

#include <actionlib/server/action_server.h>
#include <baxter_core_msgs/EndEffectorCommand.h>
#include <baxter_core_msgs/HeadPanCommand.h>
#include <baxter_core_msgs/JointCommand.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <fmt/format.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/Bool.h>
#include <std_msgs/Empty.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

#include "robot/ros/baxter_wire.h"
#include "robot/ros/joint_messages.h"

namespace slamm::ros1 {
namespace {

using hardware::CommandError;
using hardware::CommandKind;
using hardware::CommandResult;
using robot::Side;
using Server = actionlib::ActionServer<control_msgs::FollowJointTrajectoryAction>;
using GoalHandle = Server::GoalHandle;
using Result = control_msgs::FollowJointTrajectoryResult;

constexpr Side kSides[2] = {Side::left, Side::right};
constexpr double kSameStartS = 1e-3;    // goals whose stamps differ less start together
constexpr double kMinCommandS = 0.02;   // a JointCommand's motion takes at least this long

Result result_of(int code, const std::string& why) {
  Result r;
  r.error_code = code;
  r.error_string = why;
  return r;
}

// The action's error code for a hardware result that is not a success.
int error_code_of(const CommandResult& r) {
  switch (r.error) {
    case CommandError::tracking_error: return Result::PATH_TOLERANCE_VIOLATED;
    case CommandError::goal_not_reached: return Result::GOAL_TOLERANCE_VIOLATED;
    default: return Result::INVALID_GOAL;
  }
}

std::string describe(const CommandResult& r) { return std::string(to_string(r.error)) + ": " + r.detail; }

struct ArmGoal {
  GoalHandle handle;
  Side side = Side::left;
  std::vector<hardware::ArmWaypoint> waypoints;
  ros::Time start;
};

}  // namespace

struct SimBaxterNode::Wire {
  hardware::SimRobot& robot;
  SimBaxterNodeOptions options;
  ros::CallbackQueue queue;
  ros::NodeHandle nh;
  std::unique_ptr<Server> servers[2];
  ros::Publisher joint_state_pub;
  ros::Subscriber joint_command_sub[2], gripper_sub[2], head_sub, enable_sub, stop_sub;

  bool enabled = true;
  std::vector<ArmGoal> pending;  // accepted, waiting for their start stamp
  std::vector<ArmGoal> active;   // what the robot's running trajectory came from
  std::optional<robot::JointVector> streamed[2];  // latest JointCommand target per arm
  std::optional<hardware::GripperAction> gripper_request[2];
  std::optional<double> head_request;
  double next_joint_state = 0;   // simulated time of the next joint state message
  Counts counts;

  Wire(hardware::SimRobot& r, const SimBaxterNodeOptions& o) : robot(r), options(o) {
    nh.setCallbackQueue(&queue);
  }

  bool trajectory_running() {
    const hardware::CommandStatus s = robot.poll();
    return s.running() && s.kind == CommandKind::trajectory;
  }

  // --- the action ---------------------------------------------------------------------------

  void on_goal(Side side, GoalHandle gh) {
    const auto goal = gh.getGoal();
    std::string why;
    auto waypoints = arm_trajectory_from_ros(robot.model().arm(side), goal->trajectory, why);
    if (!waypoints) {
      ++counts.rejected;
      gh.setRejected(result_of(Result::INVALID_JOINTS, why), why);
      return;
    }
    if (!enabled) {
      why = std::string("the robot is disabled (publish true to ") + kSuperEnableTopic + ")";
      ++counts.rejected;
      gh.setRejected(result_of(Result::INVALID_GOAL, why), why);
      return;
    }
    gh.setAccepted();
    const ros::Time stamp = goal->trajectory.header.stamp;
    pending.push_back({gh, side, std::move(*waypoints), stamp.isZero() ? ros::Time::now() : stamp});
  }

  void on_cancel(GoalHandle gh) {
    for (auto it = pending.begin(); it != pending.end(); ++it) {
      if (it->handle == gh) {
        ++counts.canceled;
        gh.setCanceled(result_of(Result::SUCCESSFUL, "cancelled before it started"));
        pending.erase(it);
        return;
      }
    }
    for (const ArmGoal& g : active) {
      if (!(g.handle == gh)) continue;
      robot.stop();
      end_active(&gh, CommandResult::failure(CommandError::stopped, "the other arm's goal was cancelled"));
      return;
    }
  }

  // Ends the goals the running trajectory came from: `cancelled` (if any) as cancelled, the
  // others by `r`.
  void end_active(const GoalHandle* cancelled, const CommandResult& r) {
    for (ArmGoal& g : active) {
      if (cancelled && g.handle == *cancelled) {
        ++counts.canceled;
        g.handle.setCanceled(result_of(Result::SUCCESSFUL, "cancelled"), "cancelled");
      } else if (r.ok()) {
        ++counts.succeeded;
        g.handle.setSucceeded(result_of(Result::SUCCESSFUL, ""));
      } else {
        ++counts.aborted;
        g.handle.setAborted(result_of(error_code_of(r), describe(r)), describe(r));
      }
    }
    active.clear();
  }

  // Starts the earliest due group of pending goals (same start stamp) as one trajectory.
  void start_due_goals() {
    if (pending.empty()) return;
    const hardware::CommandStatus s = robot.poll();
    if (s.running() && s.kind != CommandKind::trajectory) return;  // gripper or head first
    const ros::Time now = ros::Time::now();
    std::size_t first = 0;
    for (std::size_t i = 1; i < pending.size(); ++i)
      if (pending[i].start < pending[first].start) first = i;
    if (pending[first].start > now) return;
    const ros::Time start = pending[first].start;

    std::vector<ArmGoal> group, later;
    for (ArmGoal& g : pending) {
      (std::abs((g.start - start).toSec()) < kSameStartS ? group : later).push_back(std::move(g));
    }
    pending = std::move(later);
    if (trajectory_running()) {
      // A newer goal preempts the running motion, as Baxter's trajectory server does.
      robot.stop();
      end_active(nullptr, CommandResult::failure(CommandError::stopped, "preempted by a newer goal"));
    }
    hardware::JointTrajectory t;
    std::vector<ArmGoal> used;
    for (ArmGoal& g : group) {
      auto same = std::find_if(used.begin(), used.end(), [&](const ArmGoal& u) { return u.side == g.side; });
      if (same == used.end()) {
        used.push_back(std::move(g));
        continue;
      }
      // Two goals for one arm with one start: the later one counts.
      ++counts.aborted;
      same->handle.setAborted(result_of(Result::INVALID_GOAL, "replaced by a goal with the same start"));
      *same = std::move(g);
    }
    for (const ArmGoal& g : used) t.arm(g.side) = g.waypoints;
    const CommandResult r = robot.send_trajectory(t);
    active = std::move(used);
    if (!r.ok()) end_active(nullptr, r);  // the shared safety layer refused it
  }

  // --- topics -------------------------------------------------------------------------------

  void on_joint_command(Side side, const baxter_core_msgs::JointCommand& c) {
    using JC = baxter_core_msgs::JointCommand;
    if (c.mode != JC::POSITION_MODE && c.mode != JC::RAW_POSITION_MODE) {
      ROS_WARN_THROTTLE(5, "slamm sim: JointCommand mode %d is not simulated (position modes only)", c.mode);
      return;
    }
    if (c.command.size() != c.names.size()) {
      ROS_WARN_THROTTLE(5, "slamm sim: a JointCommand with %zu names and %zu values was ignored",
                        c.names.size(), c.command.size());
      return;
    }
    const robot::ArmModel& arm = robot.model().arm(side);
    const hardware::JointState now = robot.joint_state();
    robot::JointVector q = side == Side::left ? now.position.left : now.position.right;
    if (streamed[static_cast<int>(side)]) q = *streamed[static_cast<int>(side)];
    for (std::size_t c_i = 0; c_i < c.names.size(); ++c_i)
      for (int i = 0; i < robot::kArmDof; ++i)
        if (joint_name(arm, i) == c.names[c_i] && std::isfinite(c.command[c_i])) q[i] = c.command[c_i];
    streamed[static_cast<int>(side)] = q;
  }

  // A JointCommand moves the arm to its target from rest, at most as fast as the velocity limit
  // allows (a rest-to-rest cubic peaks at 1.5 times its mean speed), preempting a trajectory.
  void start_streamed() {
    if (!streamed[0] && !streamed[1]) return;
    const hardware::CommandStatus s = robot.poll();
    if (s.running() && s.kind != CommandKind::trajectory) return;
    if (s.running()) {
      robot.stop();
      end_active(nullptr, CommandResult::failure(CommandError::stopped, "preempted by a JointCommand"));
    }
    hardware::JointTrajectory t;
    const hardware::JointState now = robot.joint_state();
    for (Side side : kSides) {
      auto& target = streamed[static_cast<int>(side)];
      if (!target) continue;
      const robot::ArmModel& arm = robot.model().arm(side);
      const robot::JointVector& q = side == Side::left ? now.position.left : now.position.right;
      const robot::JointVector speed = arm.max_velocity * robot.safety_limits().velocity_scale * 0.9;
      const double time = std::max(kMinCommandS, 1.5 * ((*target - q).cwiseAbs().cwiseQuotient(speed)).maxCoeff());
      t.arm(side).push_back({time, *target});
      target.reset();
    }
    const CommandResult r = robot.send_trajectory(t);
    if (!r.ok()) ROS_WARN_STREAM("slamm sim: a JointCommand was refused: " << describe(r));
  }

  void on_gripper(Side side, const baxter_core_msgs::EndEffectorCommand& c) {
    using EC = baxter_core_msgs::EndEffectorCommand;
    if (c.command == EC::CMD_GRIP) {
      gripper_request[static_cast<int>(side)] = hardware::GripperAction::close;
    } else if (c.command == EC::CMD_RELEASE) {
      gripper_request[static_cast<int>(side)] = hardware::GripperAction::open;
    } else if (c.command != EC::CMD_CALIBRATE && c.command != EC::CMD_NO_OP &&
               c.command != EC::CMD_PREPARE_TO_GRIP) {
      ROS_WARN_STREAM("slamm sim: gripper command '" << c.command << "' is not simulated");
    }
  }

  // Gripper and head requests run when nothing else does (one command at a time).
  void start_requests() {
    if (robot.poll().running()) return;
    for (Side side : kSides) {
      auto& request = gripper_request[static_cast<int>(side)];
      if (!request) continue;
      const CommandResult r = robot.gripper(side, *request);
      request.reset();
      if (!r.ok()) ROS_WARN_STREAM("slamm sim: a gripper command was refused: " << describe(r));
      return;
    }
    if (head_request) {
      const CommandResult r = robot.head_pan(*head_request);
      head_request.reset();
      if (!r.ok()) ROS_WARN_STREAM("slamm sim: a head pan command was refused: " << describe(r));
    }
  }

  void on_stop() {
    robot.stop();
    end_active(nullptr, CommandResult::failure(CommandError::stopped, "the robot was stopped"));
    for (ArmGoal& g : pending) {
      ++counts.aborted;
      g.handle.setAborted(result_of(Result::INVALID_GOAL, "the robot was stopped"));
    }
    pending.clear();
    enabled = false;
  }

  // --- the tick -----------------------------------------------------------------------------

  void publish_joint_state() {
    if (robot.time() + 1e-9 < next_joint_state) return;
    next_joint_state = robot.time() + 1.0 / options.joint_state_rate_hz;
    joint_state_pub.publish(joint_state_to_ros(robot.model(), robot.joint_state(), ros::Time::now()));
  }

  void end_finished_goals() {
    if (active.empty() || robot.poll().running()) return;
    end_active(nullptr, robot.poll().result);
  }
};

SimBaxterNode::SimBaxterNode(hardware::SimRobot& robot, const SimBaxterNodeOptions& options)
    : wire_(std::make_unique<Wire>(robot, options)) {
  if (!ros::isInitialized()) throw std::runtime_error("SimBaxterNode: join_ros_graph() was not called");
  Wire& w = *wire_;
  w.joint_state_pub = w.nh.advertise<sensor_msgs::JointState>(kJointStatesTopic, 10);
  for (Side s : kSides) {
    const int k = static_cast<int>(s);
    w.servers[k] = std::make_unique<Server>(
        w.nh, trajectory_action(s), [&w, s](GoalHandle gh) { w.on_goal(s, gh); },
        [&w](GoalHandle gh) { w.on_cancel(gh); }, /*auto_start=*/false);
    w.servers[k]->start();
    w.joint_command_sub[k] = w.nh.subscribe<baxter_core_msgs::JointCommand>(
        joint_command_topic(s), 10, [&w, s](const baxter_core_msgs::JointCommand::ConstPtr& c) {
          w.on_joint_command(s, *c);
        });
    w.gripper_sub[k] = w.nh.subscribe<baxter_core_msgs::EndEffectorCommand>(
        gripper_command_topic(s), 10, [&w, s](const baxter_core_msgs::EndEffectorCommand::ConstPtr& c) {
          w.on_gripper(s, *c);
        });
  }
  w.head_sub = w.nh.subscribe<baxter_core_msgs::HeadPanCommand>(
      kHeadPanTopic, 10, [&w](const baxter_core_msgs::HeadPanCommand::ConstPtr& c) {
        if (std::isfinite(c->target)) w.head_request = c->target;
      });
  w.enable_sub = w.nh.subscribe<std_msgs::Bool>(
      kSuperEnableTopic, 10, [&w](const std_msgs::Bool::ConstPtr& b) { w.enabled = b->data; });
  w.stop_sub = w.nh.subscribe<std_msgs::Empty>(kSuperStopTopic, 10,
                                                [&w](const std_msgs::Empty::ConstPtr&) { w.on_stop(); });
  w.publish_joint_state();
}

SimBaxterNode::~SimBaxterNode() = default;

void SimBaxterNode::step(double seconds) {
  Wire& w = *wire_;
  w.queue.callAvailable();
  w.start_streamed();
  w.start_due_goals();
  w.start_requests();
  try {
    w.robot.advance(seconds);
  } catch (const std::runtime_error& e) {
    w.end_active(nullptr, CommandResult::failure(CommandError::backend_failure, e.what()));
    throw;
  }
  w.end_finished_goals();
  w.publish_joint_state();
}

void SimBaxterNode::run_in_real_time(const std::function<bool()>& keep_going,
                                     const std::function<void()>& after_step, double tick_s) {
  using Clock = std::chrono::steady_clock;
  const auto tick = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(tick_s));
  auto next = Clock::now();
  while (keep_going() && ros::ok()) {
    step(tick_s);
    if (after_step) after_step();
    next += tick;
    // Behind by more than a few ticks: let simulated time fall behind instead of racing.
    if (Clock::now() > next + 5 * tick) next = Clock::now();
    std::this_thread::sleep_until(next);
  }
}

SimBaxterNode::Counts SimBaxterNode::counts() const { return wire_->counts; }

}  // namespace slamm::ros1
