// Plans executed on the simulated robot: on the default scene, the manipulation planner's plan
// for an object (a grasp where the gripper fits, a poke otherwise), turned into commands by
// plan_commands() exactly as `slamm sim` does, runs through the hardware interface of SimRobot
// without a safety refusal (the planner plans inside the workspace the safety layer checks),
// moves its target at least 2 cm and every other object less than 2 mm (the paper's
// requirement for a poke: only the poked object may move). Each object runs in a fresh world
// from the neutral pose.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "robot/hardware/sim_robot.h"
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

// Plans for `object` from the neutral pose on the default scene, executes the plan and checks
// what moved. The planner gets the camera the renderer uses.
void plan_and_execute(const std::string& object) {
  quiet_ompl_logging();
  // OMPL seeds once per process (before its first draw): repeatable as long as the order of
  // the tests is.
  static const bool seeded = (seed_ompl(20240607), true);
  (void)seeded;
  const sim::Scene scene = sim::default_scene();
  SimRobot robot(scene);
  // Objects are placed resting on the table; a short settle makes the reference positions the
  // ones physics holds them at.
  robot.advance(0.2);
  const std::vector<Eigen::Vector3d> before = positions(robot);
  const std::size_t index = *robot.world().find_object(object);

  sim::Scene now = scene;
  for (std::size_t i = 0; i < now.objects.size(); ++i)
    now.objects[i].T_world_object = robot.world().object_pose(i);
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

  for (const PlanCommand& c : plan_commands(plan)) {
    const hardware::CommandResult sent =
        c.kind == PlanCommand::Kind::gripper ? robot.gripper(c.side, c.grip)
                                             : robot.send_trajectory(c.trajectory);
    ASSERT_TRUE(sent.ok()) << object << ": " << c.label << " refused: "
                           << hardware::to_string(sent.error) << ": " << sent.detail;
    const double budget = c.trajectory.duration() + 5.0;
    const hardware::CommandResult done = robot.wait(budget);
    ASSERT_TRUE(done.ok()) << object << ": " << c.label << " ended "
                           << hardware::to_string(done.error) << ": " << done.detail;
  }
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
