// Grasping with the simulated gripper: Baxter's right arm comes down over the yellow figure
// with the gripper open, closes the fingers on it, lifts it and carries it around a square.
// The figure is held by friction alone (the fingers squeeze it with their 20 N effort; no
// weld or other constraint is added): it must rise at least 10 cm and stay put in the
// gripper while carried.
#include <gtest/gtest.h>

#include <cstdio>

#include "robot/hardware/sim_robot.h"
#include "robot/kinematics/forward_kinematics.h"
#include "robot/sim/scene_parser.h"
#include "tests/robot/support/arm_motion.h"

namespace slamm::test {
namespace {

using hardware::GripperAction;
using hardware::JointTrajectory;
using hardware::SimRobot;

// The line from the arm's current endpoint to `target`, appended to `t` at `speed`.
void line_to(const SimRobot& robot, JointTrajectory& t, Side side, const Eigen::Isometry3d& target,
             double speed) {
  const robot::ArmModel& arm = robot.model().arm(side);
  auto& w = t.arm(side);
  const robot::RobotState now = robot.world().robot_positions();
  const JointVector from = !w.empty() ? w.back().q : side == Side::left ? now.left : now.right;
  const auto path = cartesian_line(arm, robot.world().T_world_base(), from, target);
  ASSERT_TRUE(path.has_value()) << "IK cannot follow the line to "
                                << target.translation().transpose();
  append_smooth(w, arm, from, *path, speed);
}

Eigen::Isometry3d endpoint_in_world(const SimRobot& robot, Side side) {
  const robot::RobotState q = robot.world().robot_positions();
  return robot.world().T_world_base() *
         robot::endpoint_pose(robot.model().arm(side), side == Side::left ? q.left : q.right);
}

TEST(SimGrasp, LiftsAndCarriesTheYellowFigureWithoutDroppingIt) {
  const sim::Scene scene = sim::default_scene();
  SimRobot robot(scene);
  const Side side = Side::right;
  const robot::ArmModel& arm = robot.model().arm(side);
  const std::size_t figure = *robot.world().find_object("yellow_figure");
  const Eigen::Vector3d c0 = robot.world().object_pose(figure).translation();
  const double table = scene.table.height;

  // Open gripper (the neutral state) above the figure, then straight down until the
  // fingertips are 1.75 cm above the table: the fingers span the figure's whole body.
  const Eigen::Vector3d grasp(c0.x(), c0.y(), table + 0.02);
  const Eigen::Vector3d above = grasp + Eigen::Vector3d(0, 0, 0.15);
  const JointVector q0 = robot.world().robot_positions().right;
  const auto q_above = solve(arm, robot.world().T_world_base(), gripper_down(above), q0);
  ASSERT_TRUE(q_above.has_value());
  JointTrajectory approach;
  append_smooth(approach.arm(side), arm, q0, joint_line(q0, *q_above), 0, 0.3);
  line_to(robot, approach, side, gripper_down(grasp), 0.05);
  hardware::CommandResult r = run(robot, approach);
  ASSERT_TRUE(r.ok()) << to_string(r.error) << ": " << r.detail;
  EXPECT_LT((robot.world().object_pose(figure).translation() - c0).norm(), 0.003)
      << "the open fingers came down on the figure";

  ASSERT_TRUE(robot.gripper(side, GripperAction::close).ok());
  r = robot.wait(3.0);
  ASSERT_TRUE(r.ok()) << to_string(r.error) << ": " << r.detail;
  const double finger = robot.joint_state().position.gripper[1];
  std::printf("[ measure  ] fingers closed on the figure at %.2f mm of 20.83 mm stroke\n",
              finger * 1e3);
  EXPECT_GT(finger, 0.01) << "the fingers closed on nothing";

  JointTrajectory lift;
  line_to(robot, lift, side, gripper_down(above), 0.05);
  r = run(robot, lift);
  ASSERT_TRUE(r.ok()) << to_string(r.error) << ": " << r.detail;
  robot.advance(0.5);
  const double lifted = robot.world().object_pose(figure).translation().z() - c0.z();
  std::printf("[ measure  ] figure lifted %.1f mm\n", lifted * 1e3);
  EXPECT_GE(lifted, 0.10);

  // Carry: a 15 cm square at the lifted height, at 10 cm/s; the figure's pose in the
  // gripper is watched every 10 ms.
  const Eigen::Isometry3d in_hand =
      endpoint_in_world(robot, side).inverse() * robot.world().object_pose(figure);
  JointTrajectory carry;
  for (const Eigen::Vector3d& corner :
       {Eigen::Vector3d(0, -0.15, 0), Eigen::Vector3d(-0.15, -0.15, 0),
        Eigen::Vector3d(-0.15, 0, 0), Eigen::Vector3d(0, 0, 0)}) {
    line_to(robot, carry, side, gripper_down(above + corner), 0.1);
  }
  ASSERT_TRUE(robot.send_trajectory(carry).ok());
  double worst_slip = 0, lowest = 1e9;
  while (robot.poll().running()) {
    robot.step(5);
    const Eigen::Isometry3d now =
        endpoint_in_world(robot, side).inverse() * robot.world().object_pose(figure);
    worst_slip = std::max(worst_slip, (now.translation() - in_hand.translation()).norm());
    lowest = std::min(lowest, robot.world().object_pose(figure).translation().z() - c0.z());
  }
  r = robot.poll().result;
  EXPECT_TRUE(r.ok()) << to_string(r.error) << ": " << r.detail;
  std::printf(
      "[ measure  ] carried %.1f s: figure slipped at most %.2f mm in the gripper, "
      "never lower than %.1f mm above its start\n",
      carry.duration(), worst_slip * 1e3, lowest * 1e3);
  EXPECT_LT(worst_slip, 0.005);
  EXPECT_GE(lowest, 0.10);
}

}  // namespace
}  // namespace slamm::test
