// The shared safety layer, through the RobotInterface contract (the simulated backend behind
// it): each rule rejects a bad command with its own reason before anything moves, one command
// runs at a time, stop() halts the arm where it is, and a blocked arm is halted with a
// tracking error instead of pushing on.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "robot/hardware/scene_safety.h"
#include "robot/hardware/sim_robot.h"
#include "robot/kinematics/forward_kinematics.h"
#include "robot/sim/scene_parser.h"
#include "tests/robot/support/arm_motion.h"

namespace slamm::test {
namespace {

using hardware::CommandError;
using hardware::CommandResult;
using hardware::GripperAction;
using hardware::JointTrajectory;
using hardware::RobotInterface;
using hardware::SimRobot;

class Safety : public testing::Test {
 protected:
  Safety() : scene_(sim::default_scene()), sim_(scene_), robot_(sim_) {}

  JointVector left() { return robot_.joint_state().position.left; }
  const robot::ArmModel& arm() const { return robot_.model().arm(Side::left); }

  // A slow (10 s) move of the left arm to `q`: only the rule under test can object to it.
  JointTrajectory slow_move_to(const JointVector& q) {
    JointTrajectory t;
    t.arm(Side::left) = {{5.0, (left() + q) / 2}, {10.0, q}};
    return t;
  }

  // Rejected for `reason`, and the arm has not moved.
  void expect_rejected(const CommandResult& r, CommandError reason) {
    expect_rejected(sim_, r, reason);
  }
  static void expect_rejected(SimRobot& robot, const CommandResult& r, CommandError reason) {
    EXPECT_EQ(r.error, reason) << to_string(r.error) << ": " << r.detail;
    EXPECT_FALSE(r.detail.empty());
    const JointVector before = robot.joint_state().position.left;
    robot.advance(0.2);
    EXPECT_LT((robot.joint_state().position.left - before).cwiseAbs().maxCoeff(), 1e-4);
    EXPECT_FALSE(robot.poll().running());
  }

  sim::Scene scene_;
  SimRobot sim_;
  RobotInterface& robot_;  // what the planner and the pipeline see
};

TEST_F(Safety, AcceptsASafeTrajectory) {
  JointVector q = left();
  q[0] += 0.2;
  const CommandResult r = run(robot_, slow_move_to(q));
  EXPECT_TRUE(r.ok()) << to_string(r.error) << ": " << r.detail;
  EXPECT_LT((left() - q).cwiseAbs().maxCoeff(), 0.01);
}

TEST_F(Safety, RejectsAnEmptyTrajectory) {
  expect_rejected(robot_.send_trajectory(JointTrajectory{}), CommandError::empty_trajectory);
}

TEST_F(Safety, RejectsNonFiniteNumbers) {
  JointVector q = left();
  q[3] = std::numeric_limits<double>::quiet_NaN();
  expect_rejected(robot_.send_trajectory(slow_move_to(q)), CommandError::not_finite);
  JointTrajectory t = slow_move_to(left());
  t.arm(Side::left)[1].time = std::numeric_limits<double>::infinity();
  expect_rejected(robot_.send_trajectory(t), CommandError::not_finite);
}

TEST_F(Safety, RejectsTimesThatDoNotIncrease) {
  JointTrajectory t = slow_move_to(left());
  t.arm(Side::left)[1].time = 4.0;  // before the first waypoint's 5 s
  expect_rejected(robot_.send_trajectory(t), CommandError::bad_timing);
  t.arm(Side::left)[0].time = -1.0;
  expect_rejected(robot_.send_trajectory(t), CommandError::bad_timing);
}

TEST_F(Safety, RejectsAStartThatIsNotWhereTheArmIs) {
  JointTrajectory t;
  JointVector q = left();
  q[1] += 0.1;
  t.arm(Side::left) = {{0.0, q}, {5.0, q}};
  expect_rejected(robot_.send_trajectory(t), CommandError::start_mismatch);
  // Within the tolerance it is the start.
  t.arm(Side::left)[0].q = left();
  t.arm(Side::left)[0].q[1] += 0.5 * robot_.safety_limits().start_tolerance;
  EXPECT_TRUE(run(robot_, t).ok());
}

TEST_F(Safety, RejectsJointPositionsOutsideTheLimits) {
  JointVector q = left();
  q[1] = arm().upper[1] + 0.05;  // s1
  const CommandResult r = robot_.send_trajectory(slow_move_to(q));
  EXPECT_NE(r.detail.find("left_s1"), std::string::npos) << r.detail;
  expect_rejected(r, CommandError::position_limit);
}

TEST_F(Safety, RejectsJointVelocitiesAboveTheLimits) {
  // 0.5 rad of s0 in 0.25 s: 2 rad/s on average, 3 rad/s at the peak (limit 1.5).
  JointTrajectory t;
  JointVector q = left();
  q[0] += 0.5;
  t.arm(Side::left) = {{0.25, q}};
  const CommandResult r = robot_.send_trajectory(t);
  EXPECT_NE(r.detail.find("left_s0"), std::string::npos) << r.detail;
  expect_rejected(r, CommandError::velocity_limit);
  // The same move over 1 s peaks at 0.75 rad/s: fine.
  t.arm(Side::left)[0].time = 1.0;
  EXPECT_TRUE(run(robot_, t).ok());
}

TEST_F(Safety, ScalesTheVelocityLimits) {
  // 0.5 rad of s0 in 1 s peaks at 0.75 rad/s: too fast at 40 % of the 1.5 rad/s limit.
  hardware::SimRobotOptions cautious;
  cautious.safety = hardware::scene_safety_limits(scene_);
  cautious.safety->velocity_scale = 0.4;
  SimRobot slow(scene_, cautious);
  JointTrajectory t;
  JointVector q = slow.joint_state().position.left;
  q[0] += 0.5;
  t.arm(Side::left) = {{1.0, q}};
  expect_rejected(slow, slow.send_trajectory(t), CommandError::velocity_limit);
  t.arm(Side::left)[0].time = 2.0;
  EXPECT_TRUE(run(slow, t).ok());
}

TEST_F(Safety, RejectsAnEndEffectorBelowTheTableTop) {
  const Eigen::Vector3d below(0.7, 0.3, scene_.table.height - 0.03);
  const auto q = solve(arm(), sim_.world().T_world_base(), gripper_down(below), left());
  ASSERT_TRUE(q.has_value());
  expect_rejected(robot_.send_trajectory(slow_move_to(*q)), CommandError::below_table);
  // 2 cm above the top is allowed (the margin is 5 mm).
  const Eigen::Vector3d above(0.7, 0.3, scene_.table.height + 0.02);
  const auto q_ok = solve(arm(), sim_.world().T_world_base(), gripper_down(above), left());
  ASSERT_TRUE(q_ok.has_value());
  JointTrajectory t = slow_move_to(*q_ok);
  EXPECT_TRUE(robot_.send_trajectory(t).ok());
}

TEST_F(Safety, RejectsAnEndEffectorOutsideTheWorkspaceBox) {
  // s0 at its upper limit swings the left arm back past the torso's front plane.
  JointVector q = left();
  q[0] = arm().upper[0];
  const Eigen::Vector3d p = robot::endpoint_pose(arm(), q).translation();
  const hardware::Workspace& ws = robot_.safety_limits().workspace;
  ASSERT_FALSE(ws.box.contains(p)) << p.transpose();
  ASSERT_GT(p.z(), ws.table_top_z + ws.min_height_above_table);
  expect_rejected(robot_.send_trajectory(slow_move_to(q)), CommandError::outside_workspace);
}

TEST_F(Safety, RejectsHeadPanOutsideTheLimits) {
  expect_rejected(robot_.head_pan(2.0), CommandError::position_limit);
  expect_rejected(robot_.head_pan(std::nan("")), CommandError::not_finite);
}

TEST_F(Safety, RejectsANewCommandWhileOneIsRunning) {
  JointVector q = left();
  q[0] += 0.2;
  ASSERT_TRUE(robot_.send_trajectory(slow_move_to(q)).ok());
  sim_.advance(0.5);
  EXPECT_EQ(robot_.send_trajectory(slow_move_to(q)).error, CommandError::busy);
  EXPECT_EQ(robot_.gripper(Side::right, GripperAction::close).error, CommandError::busy);
  EXPECT_EQ(robot_.head_pan(0.3).error, CommandError::busy);
  EXPECT_TRUE(robot_.poll().running());
  // wait() with too short a timeout leaves it running.
  EXPECT_EQ(robot_.wait(0.1).error, CommandError::timeout);
  EXPECT_TRUE(robot_.wait(20.0).ok());
  EXPECT_TRUE(robot_.gripper(Side::right, GripperAction::close).ok());
}

TEST_F(Safety, StopHaltsTheArmWhereItIs) {
  JointVector q = left();
  q[0] += 0.6;
  q[3] += 0.4;
  JointTrajectory t;
  t.arm(Side::left) = {{2.0, q}};
  ASSERT_TRUE(robot_.send_trajectory(t).ok());
  sim_.advance(0.8);  // in full swing
  ASSERT_GT(robot_.joint_state().velocity.left.cwiseAbs().maxCoeff(), 0.2);
  robot_.stop();
  const hardware::CommandStatus s = robot_.poll();
  EXPECT_EQ(s.state, hardware::CommandStatus::State::finished);
  EXPECT_EQ(s.result.error, CommandError::stopped);
  sim_.advance(0.3);
  const double speed = robot_.joint_state().velocity.left.cwiseAbs().maxCoeff();
  const Eigen::Vector3d p0 = robot::endpoint_pose(arm(), left()).translation();
  sim_.advance(1.0);
  const double drift = (robot::endpoint_pose(arm(), left()).translation() - p0).norm();
  std::printf(
      "[ measure  ] stopped in full swing: %.4f rad/s 0.3 s later, then %.3f mm drift "
      "in 1 s; %.3f rad short of the goal\n",
      speed, drift * 1e3, (q - left()).cwiseAbs().maxCoeff());
  EXPECT_LT(speed, 0.01);
  EXPECT_LT(drift, 1e-4);
  EXPECT_GT((q - left()).cwiseAbs().maxCoeff(), 0.1) << "it did not stop";
  // After a stop the robot takes commands again.
  EXPECT_TRUE(robot_.head_pan(0.2).ok());
}

TEST_F(Safety, ABlockedArmEndsWithATrackingErrorAndHolds) {
  // Straight down onto the gray box (7 cm tall): the endpoint target 1 cm above the table,
  // 6 cm into the box, is allowed by every rule, so only the box stops the arm.
  const std::size_t box = *sim_.world().find_object("gray_box");
  const Eigen::Vector3d c = sim_.world().object_pose(box).translation();
  const sim::Pose& T_wb = sim_.world().T_world_base();
  const auto q_above = solve(arm(), T_wb, gripper_down(c + Eigen::Vector3d(0, 0, 0.15)), left());
  ASSERT_TRUE(q_above.has_value());
  JointTrajectory t;
  append_smooth(t.arm(Side::left), arm(), left(), joint_line(left(), *q_above), 0, 0.3);
  const auto down =
      cartesian_line(arm(), T_wb, *q_above,
                     gripper_down(Eigen::Vector3d(c.x(), c.y(), scene_.table.height + 0.01)));
  ASSERT_TRUE(down.has_value());
  append_smooth(t.arm(Side::left), arm(), *q_above, *down, 0.05);
  ASSERT_TRUE(robot_.send_trajectory(t).ok());
  const CommandResult r = robot_.wait(t.duration() + 5);
  std::printf("%s: %s\n", to_string(r.error), r.detail.c_str());
  EXPECT_EQ(r.error, CommandError::tracking_error);
  sim_.advance(0.5);
  EXPECT_LT(robot_.joint_state().velocity.left.cwiseAbs().maxCoeff(), 0.01);
  const double moved = (sim_.world().object_pose(box).translation() - c).norm();
  std::printf("[ measure  ] blocked by the box: halted; the box moved %.2f mm\n", moved * 1e3);
  EXPECT_LT(moved, 0.01);
}

}  // namespace
}  // namespace slamm::test
