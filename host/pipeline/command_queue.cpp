#include "host/pipeline/command_queue.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "host/sim/head_camera.h"
#include "robot/planning/plan_commands.h"

namespace slamm {

CommandQueue::CommandQueue(hardware::RobotInterface& robot, const sim::Scene& workspace, planning::PlannerOptions planner)
    : robot_(robot), workspace_(workspace), planner_(robot.model(), std::move(planner)) {
  planning::quiet_ompl_logging();
  planning::seed_ompl(1);
}

void CommandQueue::plan(std::string label, std::function<PlanTarget()> target, PlanRequestOptions options) {
  queue_.push_back({.kind = Step::Kind::plan, .target = std::move(target), .plan = options, .label = std::move(label)});
}

void CommandQueue::plan_perceived(const planning::ObjectEstimate& target, std::vector<planning::ObjectEstimate> obstacles,
                                  PlanRequestOptions options) {
  const std::string label = (options.grasp_only ? "grasp " : "poke ") + target.name;
  plan(label,
       [this, target, obstacles = std::move(obstacles)] {
         return PlanTarget{planning::planning_scene_from(workspace_.T_world_torso, workspace_.table, obstacles), target};
       },
       options);
}

void CommandQueue::head(double angle) {
  queue_.push_back({.kind = Step::Kind::head, .angle = angle, .label = fmt::format("head to {:.2f}", angle)});
}

void CommandQueue::record(int frame, const std::string& label, const std::string& result) {
  log_.push_back({{"frame", frame}, {"time", robot_.joint_state().time}, {"command", label}, {"result", result}});
}

void CommandQueue::fail_group(int group) {
  std::erase_if(queue_, [&](const Step& s) { return group >= 0 && s.group == group; });
}

void CommandQueue::expand_plan(int frame, const Step& s) {
  const PlanTarget what = s.target();
  planning::PlanRequest request;
  request.current = robot_.joint_state().position;
  request.T_world_camera = head_camera_pose(workspace_, robot_.model().head(), request.current.head_pan);
  request.allow_grasp = s.plan.allow_grasp || s.plan.grasp_only;
  request.target = what.target;
  request.grasp = s.plan.grasp;
  last_plan_failure_.reset();
  last_execution_failure_.reset();
  dropped_.reset();
  const auto t0 = std::chrono::steady_clock::now();
  const planning::PlanOutcome outcome = planner_.plan(what.scene, request);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!outcome.ok()) {
    const std::string why = fmt::format("{}: {}", planning::to_string(outcome.failure().reason), outcome.failure().detail);
    record(frame, s.label, "planning failed: " + why);
    last_plan_failure_ = why;
    if (!s.plan.failure_is_result) throw std::runtime_error(fmt::format("{}: planning failed: {}", s.label, why));
    std::fprintf(stdout, "%s: planning failed (%s); skipped\n", s.label.c_str(), why.c_str());
    return;
  }
  const planning::ManipulationPlan& plan = outcome.plan();
  if (s.plan.grasp_only && plan.kind != planning::PlanKind::grasp) {
    const std::string why = "no grasp fits: " + plan.timings.search;
    record(frame, s.label, "planning failed: " + why);
    last_plan_failure_ = why;
    return;
  }
  if (s.plan.allow_grasp && plan.kind != planning::PlanKind::grasp) {
    std::fprintf(stdout, "%s: no grasp fits, the planner chose a poke (%s)\n", s.label.c_str(), plan.timings.search.c_str());
  }
  const std::string underside =
      plan.kind != planning::PlanKind::grasp || !request.grasp.show_underside ? ""
      : plan.underside_facing_deg            ? fmt::format(", its underside shown {:.0f} deg from the line of sight", *plan.underside_facing_deg)
                                             : ", its underside out of reach";
  // Which way the fingers close (yaw in the robot's base frame, modulo 180 degrees): what
  // decides whether a round object's grasp holds (README: the figure's goggles).
  std::string closing;
  if (plan.kind == planning::PlanKind::grasp && plan.grasp) {
    const Eigen::Vector3d y = plan.grasp->grasp.linear().col(1);
    const long yaw = std::lround(std::atan2(y.y(), y.x()) * 180 / std::numbers::pi);  // -180..180
    closing = fmt::format(" ({}, closing along {} deg)", plan.grasp->label, (yaw + 360) % 180);
  }
  std::fprintf(stdout, "%s: %s%s with the %s arm, %.1f s%s (planned in %.0f ms)\n", s.label.c_str(),
               planning::to_string(plan.kind), closing.c_str(), robot::to_string(plan.arm), plan.duration(),
               underside.c_str(), ms);
  std::fflush(stdout);
  record(frame, s.label, fmt::format("planned: {} with the {} arm, {:.2f} s", planning::to_string(plan.kind),
                                     robot::to_string(plan.arm), plan.duration()));
  const int group = next_group_++;
  std::vector<Step> steps;
  for (planning::PlanCommand& c : planning::plan_commands(plan)) {
    steps.push_back({.kind = c.kind == planning::PlanCommand::Kind::gripper ? Step::Kind::gripper : Step::Kind::trajectory,
                     .side = c.side,
                     .grip = c.grip,
                     .trajectory = std::move(c.trajectory),
                     .group = group,
                     .label = std::move(c.label),
                     .holds_object = c.holds_object});
  }
  queue_.insert(queue_.begin(), steps.begin(), steps.end());
}

void CommandQueue::drive(int frame) {
  while (!robot_.poll().running() && !queue_.empty()) {
    Step s = std::move(queue_.front());
    queue_.pop_front();
    hardware::CommandResult r;
    switch (s.kind) {
      case Step::Kind::plan: expand_plan(frame, s); continue;
      case Step::Kind::head: r = robot_.head_pan(s.angle); break;
      case Step::Kind::gripper: r = robot_.gripper(s.side, s.grip); break;
      case Step::Kind::trajectory: r = robot_.send_trajectory(s.trajectory); break;
    }
    if (!r.ok()) {
      record(frame, s.label, fmt::format("refused: {}: {}", hardware::to_string(r.error), r.detail));
      std::fprintf(stdout, "%s refused: %s: %s\n", s.label.c_str(), hardware::to_string(r.error), r.detail.c_str());
      last_execution_failure_ = fmt::format("{} refused: {}: {}", s.label, hardware::to_string(r.error), r.detail);
      fail_group(s.group);
      continue;
    }
    running_label_ = s.label;
    running_group_ = s.group;
    running_kind_ = s.kind;
    running_side_ = s.side;
    running_holds_ = s.holds_object;
    record(frame, s.label, "started");
    return;
  }
}

void CommandQueue::watch_grip(int frame, hardware::CommandStatus& status) {
  // The close itself is judged once it ended (the fingers pass every opening on their way);
  // what comes after it, on every frame while it runs.
  const bool closing = running_kind_ == Step::Kind::gripper;
  if (!running_holds_ || (closing && !(status.state == hardware::CommandStatus::State::finished && status.result.ok())))
    return;
  const robot::RobotDescription& d = robot_.model().description();
  const double closed_end = d.joints[*robot_.model().joint_index(d.gripper(running_side_).finger_joint)].limits.lower;
  const double opening = robot_.joint_state().position.gripper[static_cast<std::size_t>(running_side_)] - closed_end;
  if (opening >= kEmptyGripM) return;
  dropped_ = fmt::format("{} ({} fingers {:.1f} mm from closed)",
                         closing ? "the fingers closed on nothing" : "the object slipped out during " + running_label_,
                         robot::to_string(running_side_), opening * 1e3);
  record(frame, running_label_, "dropped: " + *dropped_);
  std::fprintf(stdout, "%s: dropped: %s\n", running_label_.c_str(), dropped_->c_str());
  running_holds_ = false;
  release_pending_ = true;
  if (status.running()) {
    robot_.stop();  // the arm holds where it is; turning an empty gripper shows nothing
    status = robot_.poll();
  }
}

std::optional<hardware::CommandResult> CommandQueue::check_finished(int frame) {
  hardware::CommandStatus st = robot_.poll();
  if (running_label_.empty()) return std::nullopt;
  watch_grip(frame, st);
  if (st.state != hardware::CommandStatus::State::finished) return std::nullopt;
  if (st.result.ok()) {
    record(frame, running_label_, "done");
  } else {
    const std::string why = fmt::format("{}: {}", hardware::to_string(st.result.error), st.result.detail);
    record(frame, running_label_, "failed: " + why);
    std::fprintf(stdout, "%s failed: %s\n", running_label_.c_str(), why.c_str());
    last_execution_failure_ = fmt::format("{} failed: {}", running_label_, why);
  }
  if (!st.result.ok() || release_pending_) fail_group(running_group_);
  if (release_pending_) {
    release_pending_ = false;
    queue_.push_front({.kind = Step::Kind::gripper,
                       .side = running_side_,
                       .grip = hardware::GripperAction::open,
                       .label = "gripper open (release)"});
  }
  running_label_.clear();
  running_holds_ = false;
  return st.result;
}

}  // namespace slamm
