#include "robot/planning/plan_commands.h"

namespace slamm::planning {
namespace {

using hardware::GripperAction;

// The samples as a command: times from the first, which stands for the start and is dropped,
// so the hardware's spline begins where the arm is.
hardware::JointTrajectory chunk_trajectory(const std::vector<TimedWaypoint>& samples,
                                           robot::Side side) {
  hardware::JointTrajectory t;
  if (samples.empty()) return t;
  const double t0 = samples.front().t;
  for (const TimedWaypoint& s : samples) {
    if (s.t - t0 <= 1e-9) continue;
    t.arm(side).push_back({s.t - t0, s.q});
  }
  return t;
}

}  // namespace

std::vector<PlanCommand> plan_commands(const ManipulationPlan& plan) {
  const robot::Side side = plan.arm;
  const bool poke = plan.kind == PlanKind::poke;
  std::vector<PlanCommand> out;
  // A poke pushes with the fingers together; a grasp approaches with them open.
  out.push_back({PlanCommand::Kind::gripper, side, poke ? GripperAction::close : GripperAction::open,
                 {}, poke ? "gripper close" : "gripper open"});
  std::vector<TimedWaypoint> chunk;
  std::string label;
  bool holding = false;
  const auto flush = [&] {
    if (chunk.size() >= 2) {
      out.push_back({PlanCommand::Kind::trajectory, side, GripperAction::close,
                     chunk_trajectory(chunk, side), label, holding});
    }
    chunk.clear();
    label.clear();
  };
  for (const PlanSegment& s : plan.segments) {
    if (s.kind == SegmentKind::close_gripper || s.kind == SegmentKind::open_gripper) {
      flush();
      holding = s.kind == SegmentKind::close_gripper;
      out.push_back({PlanCommand::Kind::gripper, side, holding ? GripperAction::close : GripperAction::open, {},
                     holding ? "gripper close" : "gripper open (put back)", holding});
      continue;
    }
    // A segment's first sample repeats the previous one's last.
    for (const TimedWaypoint& w : s.samples) {
      if (!chunk.empty() && w.t <= chunk.back().t) continue;
      chunk.push_back(w);
    }
    if (!label.empty()) label.push_back('+');
    label.append(to_string(s.kind));
  }
  flush();
  return out;
}

}  // namespace slamm::planning
