#include "robot/planning/plan.h"

namespace slamm::planning {

const char* to_string(FailureReason reason) {
  switch (reason) {
    case FailureReason::unreachable:
      return "unreachable";
    case FailureReason::in_collision:
      return "in collision";
    case FailureReason::no_ik:
      return "no IK";
    case FailureReason::planner_timeout:
      return "planner timeout";
    case FailureReason::invalid_input:
      return "invalid input";
    case FailureReason::planner_error:
      return "planner error";
  }
  return "unknown";
}

const char* to_string(PlanKind kind) { return kind == PlanKind::grasp ? "grasp" : "poke"; }

const char* to_string(SegmentKind kind) {
  switch (kind) {
    case SegmentKind::transit:
      return "transit";
    case SegmentKind::approach:
      return "approach";
    case SegmentKind::close_gripper:
      return "close gripper";
    case SegmentKind::lift:
      return "lift";
    case SegmentKind::carry:
      return "carry";
    case SegmentKind::view:
      return "view";
    case SegmentKind::underside:
      return "underside";
    case SegmentKind::poke:
      return "poke";
    case SegmentKind::retreat:
      return "retreat";
    case SegmentKind::place:
      return "place";
    case SegmentKind::open_gripper:
      return "open gripper";
  }
  return "unknown";
}

std::vector<TimedWaypoint> ManipulationPlan::trajectory() const {
  std::vector<TimedWaypoint> out;
  for (const PlanSegment& s : segments) {
    for (std::size_t i = 0; i < s.samples.size(); ++i) {
      if (i == 0 && !out.empty()) continue;
      out.push_back(s.samples[i]);
    }
  }
  return out;
}

}  // namespace slamm::planning
