// One grasp candidate made into an untimed plan: transit -> approach -> close -> lift ->
// carry -> view (-> underside, where asked and the arm reaches it), and to put the object back:
// carry -> place -> open -> retreat (the lift and the approach backwards, so the object goes
// down where it stood). The cheap checks (IK, straight lines) come before the transit's
// RRT-Connect.
#include <algorithm>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/planning/planning_context.h"
#include "robot/planning/underside_view.h"

namespace slamm::planning {

std::optional<ManipulationPlan> plan_grasp(ArmContext& ctx, const GraspCandidate& g, const GraspRequest& request) {
  const bool put_back = request.put_back;
  const PlannerOptions& o = ctx.options();
  const robot::RobotModel& model = ctx.planner.collision_model().model();
  const auto& grip = model.description().gripper(ctx.side);
  const double open = finger_position_for_width(model, ctx.side, grip.open_width);
  const double holding = finger_position_for_width(model, ctx.side, g.width);
  ++ctx.tally.candidates;

  // The grasp itself and the straight line back to the pre-grasp (fingers may touch the
  // object), solved backwards so that the pre-grasp lies on the grasp's IK branch.
  StageRules contact = ctx.rules(o.contact_margin, open);
  contact.fingers_may_touch_target = true;
  const CollisionChecker at_object = ctx.checker(contact, true);
  const auto q_grasp = ctx.solve(at_object, g.grasp);
  if (!q_grasp) return std::nullopt;
  auto back = ctx.line(at_object, *q_grasp, g.pre_grasp);
  if (!back) return std::nullopt;
  std::reverse(back->begin(), back->end());
  const StageRules free = ctx.rules(ctx.transit_margin, open);
  const CollisionChecker in_free_space = ctx.checker(free, true);
  if (const auto c = in_free_space.first_contact(back->front())) {
    ++ctx.tally.in_collision;
    ctx.tally.last_contact = "pre-grasp: " + c->a + " - " + c->b;
    return std::nullopt;
  }

  // The object from here on moves with the hand: its geometry in the last arm link's frame.
  const robot::ArmFrames at_grasp = robot::arm_frames(ctx.arm(), *q_grasp);
  const Eigen::Isometry3d T_link_base = at_grasp.links[robot::kArmDof - 1].inverse();
  std::vector<Convex> carried;
  for (const Convex& c : ctx.target.parts) carried.push_back(transformed(T_link_base, c));
  const Eigen::Isometry3d T_endpoint_object = at_grasp.endpoint.inverse() * ctx.box.T_base_box;

  StageRules lift = ctx.rules(o.contact_margin, holding);
  lift.carried = carried;
  lift.carried_may_touch_table = true;
  const CollisionChecker lifting = ctx.checker(lift, false);
  Eigen::Isometry3d lifted = g.grasp;
  lifted.translation().z() += o.lift_height;
  const auto up = ctx.line(lifting, *q_grasp, lifted);
  if (!up) return std::nullopt;

  StageRules carry = ctx.rules(ctx.transit_margin, holding);
  carry.carried = carried;
  const CollisionChecker carrying = ctx.checker(carry, false);
  const Eigen::Isometry3d T_base_object_lifted =
      robot::endpoint_pose(ctx.arm(), up->back()) * T_endpoint_object;
  const Eigen::Vector3d hold = hold_point(ctx.T_base_camera, ctx.side, o.view);
  auto q_view = ctx.solve(carrying, view_start_pose(T_base_object_lifted, T_endpoint_object, hold));
  if (!q_view) return std::nullopt;
  q_view = centre_wrist_roll(carrying, *q_view, T_endpoint_object);
  const ViewKeyframes views =
      view_keyframes(carrying, *q_view, T_endpoint_object, ctx.T_base_camera, o.view);
  if (views.reached == 0) {
    ++ctx.tally.no_ik;
    return std::nullopt;
  }
  // The underside last, where the arm can show it (underside_view.h): turned in place there
  // and back the same way, keyframe by keyframe, to where the spin ended (a fast carry from
  // upside down swung the figure out of the fingers, MuJoCo in test_plan_execution). The view
  // goes on without it where the arm cannot.
  const auto under = request.show_underside
                         ? underside_view(carrying, views.path.back(), T_endpoint_object, ctx.T_base_camera,
                                          ctx.box.extents.maxCoeff() / 2, o.view, o.underside)
                         : std::nullopt;
  std::vector<JointVector> underside_path;
  if (under) {
    underside_path.push_back(views.path.back());
    underside_path.insert(underside_path.end(), under->path.begin(), under->path.end());
    underside_path.insert(underside_path.end(), under->path.rbegin() + 1, under->path.rend());
    underside_path.push_back(views.path.back());
  }

  // The expensive part last: joint-space motions, OMPL where the straight line collides.
  const auto to_view = ctx.transit(carrying, up->back(), *q_view);
  if (!to_view) return std::nullopt;
  const auto to_pre = ctx.transit(in_free_space, ctx.q_current(), back->front());
  if (!to_pre) return std::nullopt;
  std::optional<std::vector<JointVector>> to_lifted;
  if (put_back && !(to_lifted = ctx.transit(carrying, views.path.back(), up->back()))) return std::nullopt;

  ManipulationPlan plan;
  plan.kind = PlanKind::grasp;
  plan.arm = ctx.side;
  plan.grasp = g;
  plan.target = ctx.target;
  plan.view_keyframes_requested = views.requested;
  plan.view_keyframes_reached = views.reached;
  if (under) plan.underside_facing_deg = under->facing_deg;
  plan.segments.push_back({SegmentKind::transit, *to_pre, {}, open, free, true});
  plan.segments.push_back({SegmentKind::approach, *back, {}, open, contact, true});
  StageRules closing = contact;
  closing.gripper = holding;  // checked at the end: the fingers only move towards the object
  plan.segments.push_back({SegmentKind::close_gripper, {*q_grasp}, {}, holding, closing, true});
  plan.segments.push_back({SegmentKind::lift, *up, {}, holding, lift, false});
  plan.segments.push_back({SegmentKind::carry, *to_view, {}, holding, carry, false});
  plan.segments.push_back({SegmentKind::view, views.path, {}, holding, carry, false});
  if (under) plan.segments.push_back({SegmentKind::underside, underside_path, {}, holding, carry, false});
  if (put_back) {
    plan.segments.push_back({SegmentKind::carry, *to_lifted, {}, holding, carry, false});
    plan.segments.push_back({SegmentKind::place, {up->rbegin(), up->rend()}, {}, holding, lift, false});
    // Checked open, at its end: the fingers only move away from the object.
    plan.segments.push_back({SegmentKind::open_gripper, {*q_grasp}, {}, open, contact, true});
    plan.segments.push_back({SegmentKind::retreat, {back->rbegin(), back->rend()}, {}, open, contact, true});
  }
  return plan;
}

}  // namespace slamm::planning
