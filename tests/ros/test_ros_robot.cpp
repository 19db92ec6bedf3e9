// The real-robot backend (robot/ros/ros_robot.h) against the simulated Baxter on the wire
// (`slamm sim --ros`, a separate process), over a ROS master this test starts: trajectories
// through the FollowJointTrajectory action and as streamed JointCommands, the head and the
// grippers, stop(), a goal the robot rejects, and the watchdog when the robot's node dies.
// C++17, like everything that includes ROS.
#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "robot/kinematics/robot_model.h"
#include "robot/ros/baxter_wire.h"
#include "robot/ros/ros_node.h"
#include "robot/ros/ros_robot.h"
#include "robot/sim/scene_parser.h"
#include "robot/hardware/scene_safety.h"
#include "tests/ros/ros_test_graph.h"

namespace {

using slamm::hardware::CommandError;
using slamm::hardware::GripperAction;
using slamm::hardware::JointTrajectory;
using slamm::robot::JointVector;
using slamm::robot::Side;

const auto* const kGraph = ::testing::AddGlobalTestEnvironment(new slamm::test::RosGraph("slamm_test_ros_robot"));

slamm::ros1::RosRobotOptions options() {
  slamm::ros1::RosRobotOptions o;
  o.limits = slamm::hardware::scene_safety_limits(slamm::sim::default_scene());
  o.connect_timeout_s = 60;  // the robot's process starts beside other tests on two cores
  return o;
}

JointVector arm_q(const slamm::hardware::JointState& s, Side side) {
  return side == Side::left ? s.position.left : s.position.right;
}

// A small, safe move of one arm from where it is: shoulder out, elbow and wrist a little.
JointVector offset_goal(const JointVector& q, double sign) {
  JointVector d;
  d << 0.12, -0.08, 0.05, 0.10, 0.0, -0.08, 0.1;
  return q + sign * d;
}

class RosRobotOverTheWire : public ::testing::Test {
 protected:
  void SetUp() override { sim_ = std::make_unique<slamm::test::SimRobotProcess>(); }
  void TearDown() override {
    if (HasFailure() && sim_) std::cerr << "slamm sim --ros said:\n" << sim_->log();
  }
  std::unique_ptr<slamm::test::SimRobotProcess> sim_;
};

TEST_F(RosRobotOverTheWire, ATrajectoryGoesThroughTheActionToItsGoal) {
  slamm::ros1::RosRobot robot(slamm::robot::baxter_model(), options());
  ASSERT_TRUE(robot.uses_trajectory_action());
  const slamm::hardware::JointState start = robot.joint_state();
  JointTrajectory t;
  const JointVector goal = offset_goal(arm_q(start, Side::left), 1);
  t.arm(Side::left) = {{0.8, (arm_q(start, Side::left) + goal) / 2}, {1.6, goal}};
  const auto r = robot.send_trajectory(t);
  ASSERT_TRUE(r.ok()) << r.detail;
  const auto done = robot.wait(30);
  ASSERT_TRUE(done.ok()) << to_string(done.error) << ": " << done.detail;
  const slamm::hardware::JointState end = robot.joint_state();
  EXPECT_LT((arm_q(end, Side::left) - goal).cwiseAbs().maxCoeff(), 0.01);
  // The other arm held still.
  EXPECT_LT((arm_q(end, Side::right) - arm_q(start, Side::right)).cwiseAbs().maxCoeff(), 0.01);

  // Both arms in one trajectory: two goals with one start stamp, run together.
  JointTrajectory both;
  both.arm(Side::left) = {{1.2, arm_q(start, Side::left)}};
  const JointVector right_goal = offset_goal(arm_q(start, Side::right), -1);
  both.arm(Side::right) = {{1.2, right_goal}};
  ASSERT_TRUE(robot.send_trajectory(both).ok());
  const auto done2 = robot.wait(30);
  ASSERT_TRUE(done2.ok()) << to_string(done2.error) << ": " << done2.detail;
  const slamm::hardware::JointState end2 = robot.joint_state();
  EXPECT_LT((arm_q(end2, Side::left) - arm_q(start, Side::left)).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_LT((arm_q(end2, Side::right) - right_goal).cwiseAbs().maxCoeff(), 0.01);
}

TEST_F(RosRobotOverTheWire, StreamedJointCommandsReachTheGoalWithoutTheAction) {
  auto o = options();
  o.stream_joint_commands = true;
  slamm::ros1::RosRobot robot(slamm::robot::baxter_model(), o);
  ASSERT_FALSE(robot.uses_trajectory_action());
  const JointVector goal = offset_goal(arm_q(robot.joint_state(), Side::right), 1);
  JointTrajectory t;
  t.arm(Side::right) = {{1.5, goal}};
  ASSERT_TRUE(robot.send_trajectory(t).ok());
  const auto done = robot.wait(30);
  ASSERT_TRUE(done.ok()) << to_string(done.error) << ": " << done.detail;
  EXPECT_LT((arm_q(robot.joint_state(), Side::right) - goal).cwiseAbs().maxCoeff(), 0.01);
}

TEST_F(RosRobotOverTheWire, TheHeadAndTheGrippersFollowTheirCommands) {
  slamm::ros1::RosRobot robot(slamm::robot::baxter_model(), options());
  ASSERT_TRUE(robot.head_pan(0.3).ok());
  const auto head = robot.wait(30);
  ASSERT_TRUE(head.ok()) << head.detail;
  EXPECT_NEAR(robot.joint_state().position.head_pan, 0.3, 0.01);

  ASSERT_TRUE(robot.gripper(Side::left, GripperAction::close).ok());
  const auto closed = robot.wait(30);
  ASSERT_TRUE(closed.ok()) << closed.detail;
  EXPECT_LT(robot.joint_state().position.gripper[0], 0.002);  // closed on nothing: the stroke's end
  ASSERT_TRUE(robot.gripper(Side::left, GripperAction::open).ok());
  ASSERT_TRUE(robot.wait(30).ok());
  EXPECT_GT(robot.joint_state().position.gripper[0], 0.018);
}

TEST_F(RosRobotOverTheWire, StopCancelsTheGoalAndTheArmHolds) {
  slamm::ros1::RosRobot robot(slamm::robot::baxter_model(), options());
  const JointVector start = arm_q(robot.joint_state(), Side::left);
  JointTrajectory t;
  t.arm(Side::left) = {{4.0, offset_goal(start, 1)}};
  ASSERT_TRUE(robot.send_trajectory(t).ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  robot.stop();
  EXPECT_EQ(robot.poll().result.error, CommandError::stopped);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const JointVector stopped = arm_q(robot.joint_state(), Side::left);
  EXPECT_GT((stopped - start).cwiseAbs().maxCoeff(), 0.005) << "it had moved before the stop";
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  EXPECT_LT((arm_q(robot.joint_state(), Side::left) - stopped).cwiseAbs().maxCoeff(), 0.005)
      << "the arm went on after the stop";
  // The robot takes the next command.
  JointTrajectory back;
  back.arm(Side::left) = {{1.5, start}};
  ASSERT_TRUE(robot.send_trajectory(back).ok());
  const auto done = robot.wait(30);
  EXPECT_TRUE(done.ok()) << done.detail;
}

TEST_F(RosRobotOverTheWire, TheRobotRejectsAGoalForJointsItDoesNotHave) {
  slamm::ros1::RosRobot robot(slamm::robot::baxter_model(), options());  // waits for the robot
  actionlib::SimpleActionClient<control_msgs::FollowJointTrajectoryAction> client(
      slamm::ros1::trajectory_action(Side::left), true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(30)));
  control_msgs::FollowJointTrajectoryGoal goal;
  goal.trajectory.joint_names = {"left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "right_w2"};
  trajectory_msgs::JointTrajectoryPoint p;
  p.positions.assign(7, 0.0);
  p.time_from_start = ros::Duration(1.0);
  goal.trajectory.points = {p};
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(30)));
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::REJECTED);
  EXPECT_EQ(client.getResult()->error_code, control_msgs::FollowJointTrajectoryResult::INVALID_JOINTS);
  EXPECT_NE(client.getResult()->error_string.find("right_w2"), std::string::npos) << client.getResult()->error_string;
}

TEST_F(RosRobotOverTheWire, TheWatchdogStopsAndReportsWhenTheRobotsNodeDies) {
  slamm::ros1::RosRobot robot(slamm::robot::baxter_model(), options());
  const JointVector start = arm_q(robot.joint_state(), Side::left);
  JointTrajectory t;
  t.arm(Side::left) = {{5.0, offset_goal(start, 1)}};
  ASSERT_TRUE(robot.send_trajectory(t).ok());
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  ASSERT_TRUE(robot.poll().running());
  const auto killed = std::chrono::steady_clock::now();
  sim_->kill_now();
  const auto r = robot.wait(10);
  const double after = std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count();
  EXPECT_EQ(r.error, CommandError::backend_failure) << r.detail;
  EXPECT_NE(r.detail.find("/robot/joint_states"), std::string::npos) << r.detail;
  EXPECT_LT(after, 2.0) << "the watchdog took " << after << " s";
  // Nothing more is accepted as running: the next command is refused by the same watchdog.
  JointTrajectory again;
  again.arm(Side::left) = {{1.0, start}};
  if (robot.send_trajectory(again).ok()) {
    EXPECT_EQ(robot.wait(5).error, CommandError::backend_failure);
  }
}

TEST(RosRobotWithoutARobot, ConnectingIsAOneLineErrorNamingTheTopic) {
  auto o = options();
  o.connect_timeout_s = 1;
  try {
    slamm::ros1::RosRobot robot(slamm::robot::baxter_model(), o);
    FAIL() << "connected to a robot that is not there";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/robot/joint_states"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

}  // namespace
