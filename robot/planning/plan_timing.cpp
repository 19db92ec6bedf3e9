#include "robot/planning/plan_timing.h"

#include <limits>

#include "robot/kinematics/forward_kinematics.h"

namespace slamm::planning {
namespace {

// Pieces per second that make the tool move at `speed` along a line of evenly spaced steps.
double piece_rate(const robot::ArmModel& arm, const std::vector<JointVector>& path, double speed) {
  if (path.size() < 2) return std::numeric_limits<double>::infinity();
  const double length = (robot::endpoint_pose(arm, path.back()).translation() -
                         robot::endpoint_pose(arm, path.front()).translation())
                            .norm();
  if (length <= 0) return std::numeric_limits<double>::infinity();
  return speed * static_cast<double>(path.size() - 1) / length;
}

}  // namespace

void time_plan(ManipulationPlan& plan, const robot::ArmModel& arm, const TimingLimits& limits,
               const PlannerOptions& o) {
  double t = 0;
  for (PlanSegment& s : plan.segments) {
    switch (s.kind) {
      case SegmentKind::transit:
      case SegmentKind::carry:
      case SegmentKind::underside:
        s.samples = time_parameterize(s.path, limits, Blend::stop_at_vertices, t, o.sample_dt);
        break;
      case SegmentKind::view: {
        s.samples = time_parameterize(s.path, limits, Blend::stop_at_vertices, t, o.sample_dt);
        const double natural = s.samples.back().t - t;
        if (natural > 0 && natural < o.view.duration_s())
          s.samples = time_parameterize(s.path, slowed(limits, o.view.duration_s() / natural),
                                        Blend::stop_at_vertices, t, o.sample_dt);
        break;
      }
      case SegmentKind::approach:
      case SegmentKind::lift:
      case SegmentKind::poke:
      case SegmentKind::retreat:
      case SegmentKind::place: {
        const double speed = s.kind == SegmentKind::approach ? o.approach_speed
                             : s.kind == SegmentKind::poke   ? o.poke_speed
                                                             : o.lift_speed;
        s.samples = time_parameterize(s.path, limits, Blend::one_profile, t, o.sample_dt,
                                      piece_rate(arm, s.path, speed));
        break;
      }
      case SegmentKind::close_gripper:
      case SegmentKind::open_gripper:
        s.samples = hold(s.path.front(), t, o.gripper_close_s, o.sample_dt);
        break;
    }
    t = s.samples.back().t;
  }
}

}  // namespace slamm::planning
