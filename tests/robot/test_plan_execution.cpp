// Plans executed on the simulated robot: on the default scene, the manipulation planner's plan
// for an object (a grasp where the gripper fits, a poke otherwise), turned into commands by
// plan_commands() exactly as `slamm sim` does, runs through the hardware interface of SimRobot
// without a safety refusal (the planner plans inside the workspace the safety layer checks),
// moves its target at least 2 cm and every other object less than 2 mm (the paper's
// requirement for a poke: only the poked object may move). Each object runs in a fresh world
// from the neutral pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "robot/hardware/sim_robot.h"
#include "robot/kinematics/forward_kinematics.h"
#include "robot/planning/joint_space_planner.h"
#include "robot/planning/manipulation_planner.h"
#include "robot/planning/plan_commands.h"
#include "robot/planning/planning_scene.h"
#include "robot/sim/scene_parser.h"
#include "robot/sim/table_workspace.h"

namespace slamm::planning {
namespace {

using hardware::SimRobot;

constexpr double kSettleS = 1.0;      // after the last command: let a pushed object come to rest
constexpr double kTargetMoves = 0.02;  // m
constexpr double kOthersStay = 0.002;  // m

std::vector<Eigen::Vector3d> positions(const SimRobot& robot) {
  std::vector<Eigen::Vector3d> p;
  for (const auto& T : robot.world().object_poses()) p.push_back(T.translation());
  return p;
}

// Runs the plan's commands on the robot, each to its end; `during` (may be empty) is called every
// quarter of a second of a trajectory's run.
void execute(SimRobot& robot, const ManipulationPlan& plan,
             const std::function<void(const PlanCommand&)>& during = {}) {
  for (const PlanCommand& c : plan_commands(plan)) {
    const hardware::CommandResult sent =
        c.kind == PlanCommand::Kind::gripper ? robot.gripper(c.side, c.grip)
                                             : robot.send_trajectory(c.trajectory);
    ASSERT_TRUE(sent.ok()) << plan.object << ": " << c.label << " refused: "
                           << hardware::to_string(sent.error) << ": " << sent.detail;
    if (during && c.kind != PlanCommand::Kind::gripper) {
      for (double t = 0; t < c.trajectory.duration(); t += 0.25) {
        robot.advance(0.25);
        during(c);
      }
    }
    const double budget = c.trajectory.duration() + 5.0;
    const hardware::CommandResult done = robot.wait(budget);
    ASSERT_TRUE(done.ok()) << plan.object << ": " << c.label << " ended "
                           << hardware::to_string(done.error) << ": " << done.detail;
  }
}

// The scene with its objects where the simulated world has them now.
sim::Scene scene_now(const SimRobot& robot, const sim::Scene& scene) {
  sim::Scene now = scene;
  for (std::size_t i = 0; i < now.objects.size(); ++i)
    now.objects[i].T_world_object = robot.world().object_pose(i);
  return now;
}

// Where a held object sits in the hand, sampled while a plan runs (execute's `during`): how far
// it slid and turned from where it sat as the first holding command began, and how near it came
// to upside down (gravity along its own up axis: 1).
struct InHand {
  InHand(SimRobot& r, const sim::Scene& scene, robot::Side side, std::size_t index)
      : robot(r), arm(side), object(index), T_world_base(planning_scene_from(scene).T_world_base) {}
  void sample(const PlanCommand& c) {
    if (!c.holds_object) return;
    const hardware::JointState& js = robot.joint_state();
    const robot::JointVector& q = arm == robot::Side::left ? js.position.left : js.position.right;
    const Eigen::Isometry3d T_world_object = robot.world().object_pose(object);
    const Eigen::Isometry3d T =
        (T_world_base * robot::endpoint_pose(robot.model().arm(arm), q)).inverse() * T_world_object;
    if (!lifted) lifted = T;
    slid = std::max(slid, (T.translation() - lifted->translation()).norm());
    swung = std::max(swung, Eigen::AngleAxisd(lifted->linear().transpose() * T.linear()).angle());
    upside_down = std::max(upside_down, -T_world_object.linear().col(2).z());
  }
  SimRobot& robot;
  robot::Side arm;
  std::size_t object;
  Eigen::Isometry3d T_world_base;
  std::optional<Eigen::Isometry3d> lifted;
  double slid = 0, swung = 0, upside_down = -1;
};

// A grasp of the figure from where the robot and the figure are now; the planner gets the
// camera the renderer uses.
PlanOutcome plan_figure(SimRobot& robot, const sim::Scene& scene, const GraspRequest& grasp) {
  PlannerOptions options;
  options.joint.time_limit_s = 5.0;  // the dev preset's sanitizers slow collision checks ~100x
  const ManipulationPlanner planner(robot.model(), options);
  const sim::Scene now = scene_now(robot, scene);
  PlanRequest request;
  request.target = estimate_from_object(now.objects[*robot.world().find_object("yellow_figure")]);
  request.current = robot.joint_state().position;
  request.T_world_camera = sim::camera_pose_in_world(scene, robot.model().head());
  request.grasp = grasp;
  return planner.plan(planning_scene_from(now, "yellow_figure"), request);
}

void seed_once() {
  quiet_ompl_logging();
  // OMPL seeds once per process (before its first draw): repeatable as long as the order of
  // the tests is.
  static const bool seeded = (seed_ompl(20240607), true);
  (void)seeded;
}

// Plans for `object` from the neutral pose on the default scene, executes the plan and checks
// what moved. The planner gets the camera the renderer uses.
void plan_and_execute(const std::string& object) {
  seed_once();
  const sim::Scene scene = sim::default_scene();
  SimRobot robot(scene);
  // Objects are placed resting on the table; a short settle makes the reference positions the
  // ones physics holds them at.
  robot.advance(0.2);
  const std::vector<Eigen::Vector3d> before = positions(robot);
  const std::size_t index = *robot.world().find_object(object);

  const sim::Scene now = scene_now(robot, scene);
  PlannerOptions options;
  options.joint.time_limit_s = 5.0;  // the dev preset's sanitizers slow collision checks ~100x
  const ManipulationPlanner planner(robot.model(), options);
  PlanRequest request;
  request.target = estimate_from_object(now.objects[index]);
  request.current = robot.joint_state().position;
  request.T_world_camera = sim::camera_pose_in_world(scene, robot.model().head());
  const PlanOutcome outcome = planner.plan(planning_scene_from(now, object), request);
  ASSERT_TRUE(outcome.ok()) << object << ": " << to_string(outcome.failure().reason) << ": "
                            << outcome.failure().detail;
  const ManipulationPlan& plan = outcome.plan();

  ASSERT_NO_FATAL_FAILURE(execute(robot, plan));
  robot.advance(kSettleS);

  const std::vector<Eigen::Vector3d> after = positions(robot);
  std::printf("[ measure  ] %-15s %-5s with the %-5s arm, %5.1f s:", object.c_str(),
              to_string(plan.kind), robot::to_string(plan.arm), plan.duration());
  for (std::size_t i = 0; i < after.size(); ++i) {
    const double moved = (after[i] - before[i]).norm();
    std::printf(" %s %.1f mm%s", robot.world().object_name(i).c_str(), moved * 1000,
                i + 1 < after.size() ? "," : "\n");
    if (i == index) {
      EXPECT_GE(moved, kTargetMoves) << object << " is the target and barely moved";
      // A grasp plan ends with the object turning in front of the camera (its view segment):
      // still in the gripper, so well above where it stood. A dropped object lies on the table.
      if (plan.kind == PlanKind::grasp) {
        EXPECT_GT(after[i].z() - before[i].z(), 0.05) << object << " was dropped during the carry or the views";
      }
    } else {
      EXPECT_LT(moved, kOthersStay) << robot.world().object_name(i) << " moved when " << object
                                    << " was manipulated";
    }
  }
}

// The tape dispenser's poke was refused: its transit crossed the workspace top, which the
// planner did not know of.
TEST(PlanExecution, TapeDispenserPokeRunsOnTheSimulatedRobot) {
  plan_and_execute("tape_dispenser");
}

TEST(PlanExecution, EveryObjectsPlanRunsOnTheSimulatedRobot) {
  for (const sim::SceneObject& o : sim::default_scene().objects) {
    SCOPED_TRACE(o.name);
    plan_and_execute(o.name);
  }
}

// A grasp that puts the figure back, then a second grasp across the first: the figure stays in
// the fingers while it is carried and turned (measured: how far it slides and swings there),
// stands where it stood (the place is the lift backwards), the gripper let go of it, and the
// second grasp's fingers close at least 60 degrees from the first's - what they hid is in view.
TEST(PlanExecution, TheFigureIsPutBackAndGraspedAgainAcrossTheFirstGrip) {
  seed_once();
  const sim::Scene scene = sim::default_scene();
  SimRobot robot(scene);
  robot.advance(0.2);
  const std::size_t index = *robot.world().find_object("yellow_figure");
  const Eigen::Isometry3d stood = robot.world().object_pose(index);
  const PlanOutcome first = plan_figure(robot, scene, {.put_back = true});
  ASSERT_TRUE(first.ok()) << to_string(first.failure().reason) << ": " << first.failure().detail;
  ASSERT_EQ(first.plan().kind, PlanKind::grasp);
  ASSERT_EQ(first.plan().segments.back().kind, SegmentKind::retreat);
  // Where the figure sits in the hand while it is carried, against where it sat as the lift
  // began: what the run's GraspFollower assumes fixed. Held by its top, it slides and swings
  // about the fingers' axis as the hand turns it.
  InHand held(robot, scene, first.plan().arm, index);
  const auto in_hand = [&](const PlanCommand& c) { held.sample(c); };
  ASSERT_NO_FATAL_FAILURE(execute(robot, first.plan(), in_hand));
  std::printf("[ measure  ] carried, the figure slid up to %.1f mm and turned up to %.1f deg in the fingers\n",
              held.slid * 1e3, held.swung * 180 / std::numbers::pi);
  EXPECT_LT(held.slid, 0.02) << "held, it does not slide out";
  EXPECT_LT(held.swung, 10 * std::numbers::pi / 180);
  robot.advance(kSettleS);
  const Eigen::Isometry3d placed = robot.world().object_pose(index);
  const double moved = (placed.translation() - stood.translation()).norm();
  const double tilt = std::acos(std::clamp(placed.linear().col(2).dot(stood.linear().col(2)), -1.0, 1.0));
  std::printf("[ measure  ] put back %.1f mm from where it stood, tilted %.2f deg, in %.1f s\n", moved * 1e3,
              tilt * 180 / std::numbers::pi, first.plan().duration());
  EXPECT_LT(moved, 0.01);
  EXPECT_LT(tilt, 5 * std::numbers::pi / 180) << "it stands upright";
  const std::size_t arm = static_cast<std::size_t>(first.plan().arm);
  const double open = robot.joint_state().position.gripper[arm];
  EXPECT_GT(open, finger_position_for_width(robot.model(), first.plan().arm, first.plan().grasp->width))
      << "the fingers let go";

  const Eigen::Vector3d closed_along = held.T_world_base.linear() * first.plan().grasp->grasp.linear().col(1);
  const PlanOutcome second = plan_figure(robot, scene, {.closing_across = closed_along});
  ASSERT_TRUE(second.ok()) << to_string(second.failure().reason) << ": " << second.failure().detail;
  ASSERT_EQ(second.plan().kind, PlanKind::grasp) << "the planner fell back to a poke";
  const Eigen::Vector3d closes_along = held.T_world_base.linear() * second.plan().grasp->grasp.linear().col(1);
  const double across = std::acos(std::abs(closes_along.dot(closed_along))) * 180 / std::numbers::pi;
  std::printf("[ measure  ] the second grasp closes %.0f deg from the first (%s)\n", across,
              second.plan().grasp->label.c_str());
  EXPECT_GE(across, 60 - 1e-6);
  ASSERT_NO_FATAL_FAILURE(execute(robot, second.plan()));
  EXPECT_GT(robot.world().object_pose(index).translation().z() - placed.translation().z(), 0.05)
      << "the second grasp holds it up";
}

// The grasp that also turns the figure upside down to show the camera its underside
// (GraspRequest::show_underside), run with two models of the fingers' contacts: point contacts
// (MuJoCo's condim 3, the simulator's default) and pads that resist torsion about their normal
// (condim 4). With pads the figure stays in the fingers upside down and is put back where it
// stood; with point contacts it pivots about the fingers' axis, turns over and falls out
// (measured, not asserted: it is why show_underside is off by default).
TEST(PlanExecution, AFigureTurnedUpsideDownStaysOnlyInFingersThatResistTorsion) {
  seed_once();
  const sim::Scene scene = sim::default_scene();
  for (const int condim : {4, 3}) {
    SCOPED_TRACE(condim);
    hardware::SimRobotOptions sim_options;
    sim_options.physics.robot.finger_condim = condim;
    SimRobot robot(scene, sim_options);
    robot.advance(0.2);
    const std::size_t index = *robot.world().find_object("yellow_figure");
    const Eigen::Isometry3d stood = robot.world().object_pose(index);
    const PlanOutcome plan = plan_figure(robot, scene, {.put_back = true, .show_underside = true});
    ASSERT_TRUE(plan.ok()) << to_string(plan.failure().reason) << ": " << plan.failure().detail;
    ASSERT_TRUE(plan.plan().underside_facing_deg);
    InHand held(robot, scene, plan.plan().arm, index);
    ASSERT_NO_FATAL_FAILURE(execute(robot, plan.plan(), [&](const PlanCommand& c) { held.sample(c); }));
    robot.advance(kSettleS);
    const double moved = (robot.world().object_pose(index).translation() - stood.translation()).norm();
    std::printf("[ measure  ] condim %d: turned to %.0f deg from upside down, the figure slid up to %.1f mm and "
                "turned up to %.1f deg in the fingers, ends %.1f mm from where it stood\n",
                condim, std::acos(std::clamp(held.upside_down, -1.0, 1.0)) * 180 / std::numbers::pi,
                held.slid * 1e3, held.swung * 180 / std::numbers::pi, moved * 1e3);
    if (condim == 3) continue;
    EXPECT_GT(held.upside_down, std::cos(45 * std::numbers::pi / 180)) << "its underside was turned up to the camera";
    EXPECT_LT(held.slid, 0.02) << "held, it does not slide out";
    EXPECT_LT(held.swung, 10 * std::numbers::pi / 180);
    EXPECT_LT(moved, 0.01) << "put back where it stood";
  }
}

// The planner and the safety layer read one workspace, and a state the planner accepts is
// inside it: the checker rejects an endpoint above the workspace's top.
TEST(PlanExecution, PlannerRejectsStatesOutsideTheSafetyWorkspace) {
  const sim::Scene scene = sim::default_scene();
  const PlanningScene ps = planning_scene_from(scene);
  const SimRobot robot(scene);
  const robot::Workspace safety = robot.safety_limits().workspace;
  EXPECT_TRUE(ps.workspace.box.isApprox(safety.box, 0));
  EXPECT_EQ(ps.workspace.table_top_z, safety.table_top_z);
  EXPECT_EQ(ps.workspace.min_height_above_table, safety.min_height_above_table);

  const RobotCollisionModel collision(robot.model());
  robot::RobotState state;
  state.left = state.right = robot::baxter_neutral_configuration();
  const CollisionChecker checker(collision, ps, nullptr, robot::Side::left, state, StageRules{});
  EXPECT_TRUE(checker.valid(state.left)) << "the neutral pose is inside the workspace";
  // Shoulder up (s1 negative lifts the arm), elbow straight: the hand points up past 1 m
  // above the table top, above the workspace's top.
  robot::JointVector up = robot::JointVector::Zero();
  up[1] = -1.5;
  const Eigen::Vector3d p = robot::endpoint_pose(robot.model().arm(robot::Side::left), up).translation();
  ASSERT_GT(p.z(), safety.box.max().z()) << "the test pose must be above the workspace";
  const auto contact = checker.first_contact(up);
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->b, "workspace");
}

}  // namespace
}  // namespace slamm::planning
