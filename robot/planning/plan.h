// What the manipulation planner returns: a plan (timed joint trajectory of one arm, in
// segments that say what the arm does and what may touch what), or a typed failure.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "robot/planning/collision_checker.h"
#include "robot/planning/grasp_generator.h"
#include "robot/planning/planning_scene.h"
#include "robot/planning/poke_generator.h"
#include "robot/planning/time_parameterization.h"

namespace slamm::planning {

enum class FailureReason {
  unreachable,      // the object lies beyond both arms' reach
  in_collision,     // configurations were found, but every one (or the start) collides
  no_ik,            // no candidate pose has an IK solution (or its straight line has none)
  planner_timeout,  // IK and collisions were fine, but RRT-Connect found no path in time
  invalid_input,    // non-finite pose, non-positive extents, start outside the joint limits
  planner_error,    // OMPL reported an error (its exception, caught)
};
const char* to_string(FailureReason reason);

struct PlanFailure {
  FailureReason reason = FailureReason::no_ik;
  std::string detail;  // one line: what was tried and what stopped it
};

enum class PlanKind { grasp, poke };
const char* to_string(PlanKind kind);

enum class SegmentKind {
  transit,        // joint-space motion to the pre-grasp or poke start (OMPL)
  approach,       // Cartesian line pre-grasp -> grasp, gripper open
  close_gripper,  // the arm holds still while the fingers close on the object
  lift,           // Cartesian line up, object held
  carry,          // joint-space motion to the view start (or back above the table), object held
  view,           // turning the object in front of the head camera
  underside,      // turning it upside down there and back, its underside to the camera
  poke,           // Cartesian line through the object, fingers closed
  retreat,        // Cartesian line up after the poke, or back to the pre-grasp after a release
  place,          // Cartesian line down to where the grasp took the object, object held
  open_gripper,   // the arm holds still while the fingers let go of the placed object
};
const char* to_string(SegmentKind kind);

struct PlanSegment {
  SegmentKind kind = SegmentKind::transit;
  std::vector<JointVector> path;       // the joint-space polyline the samples follow
  std::vector<TimedWaypoint> samples;  // timed, on the plan's clock
  double gripper = 0;                  // finger joint position (close_gripper: at its end)
  StageRules rules;                    // what this segment was checked under
  bool target_in_scene = true;         // false while the object is carried (rules.carried)
};

struct PlanTimings {
  double total_ms = 0, ik_ms = 0, ompl_ms = 0;
  int candidates_tried = 0, ompl_calls = 0;
  std::string search;  // why the candidates before the chosen one failed (one line)
};

struct ManipulationPlan {
  PlanKind kind = PlanKind::poke;
  robot::Side arm = robot::Side::left;
  std::string object;
  std::optional<GraspCandidate> grasp;
  std::optional<PokeCandidate> poke;
  Obstacle target;  // the object's collision geometry as planned against (base frame)
  std::vector<PlanSegment> segments;
  int view_keyframes_requested = 0, view_keyframes_reached = 0;
  // A grasp that shows the object's underside (underside_view.h): how far its direction stays
  // from the line of sight there.
  std::optional<double> underside_facing_deg;
  PlanTimings timings;

  double duration() const { return segments.empty() ? 0 : segments.back().samples.back().t; }
  // Every sample of every segment in time order (a segment's first sample repeats the
  // previous segment's last, and is dropped).
  std::vector<TimedWaypoint> trajectory() const;
};

// A plan or a failure.
class PlanOutcome {
 public:
  PlanOutcome(ManipulationPlan plan) : value_(std::move(plan)) {}   // NOLINT: implicit on purpose
  PlanOutcome(PlanFailure failure) : value_(std::move(failure)) {}  // NOLINT
  bool ok() const noexcept { return std::holds_alternative<ManipulationPlan>(value_); }
  const ManipulationPlan& plan() const { return std::get<ManipulationPlan>(value_); }
  const PlanFailure& failure() const { return std::get<PlanFailure>(value_); }

 private:
  std::variant<ManipulationPlan, PlanFailure> value_;
};

}  // namespace slamm::planning
