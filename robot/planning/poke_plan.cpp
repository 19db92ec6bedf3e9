// One poke candidate made into an untimed plan: transit -> poke -> retreat -> transit back,
// fingers closed.
#include "robot/planning/planning_context.h"

namespace slamm::planning {

std::optional<ManipulationPlan> plan_poke(ArmContext& ctx, const PokeCandidate& p) {
  const PlannerOptions& o = ctx.options();
  const double closed = 0;  // the fingers together make the pusher
  ++ctx.tally.candidates;
  const StageRules free = ctx.rules(ctx.transit_margin, closed);
  const CollisionChecker in_free_space = ctx.checker(free, true);
  const auto q_start = ctx.solve(in_free_space, p.start);
  if (!q_start) return std::nullopt;
  StageRules contact = ctx.rules(o.contact_margin, closed);
  contact.fingers_may_touch_target = true;
  const CollisionChecker at_object = ctx.checker(contact, true);
  const auto push = ctx.line(at_object, *q_start, p.end);
  if (!push) return std::nullopt;
  // The object has moved by now (where to is the point of the poke): the fingers may still
  // touch where it was, everything else keeps clear of it.
  Eigen::Isometry3d up = p.end;
  up.translation().z() += o.retreat_height;
  const auto retreat = ctx.line(at_object, push->back(), up);
  if (!retreat) return std::nullopt;
  const auto to_start = ctx.transit(in_free_space, ctx.q_current(), *q_start);
  if (!to_start) return std::nullopt;
  // Back to where the arm started: out of the other arm's way for the next manipulation, and
  // out of the head camera's view of what was pushed (motion verification watches it). Clear of
  // everything but the pushed object, whose new place is not known.
  const auto back = ctx.transit(ctx.checker(free, false), retreat->back(), ctx.q_current());
  if (!back) return std::nullopt;

  ManipulationPlan plan;
  plan.kind = PlanKind::poke;
  plan.arm = ctx.side;
  plan.poke = p;
  plan.target = ctx.target;
  plan.segments.push_back({SegmentKind::transit, *to_start, {}, closed, free, true});
  plan.segments.push_back({SegmentKind::poke, *push, {}, closed, contact, true});
  plan.segments.push_back({SegmentKind::retreat, *retreat, {}, closed, contact, true});
  plan.segments.push_back({SegmentKind::transit, *back, {}, closed, free, false});
  return plan;
}

}  // namespace slamm::planning
