// How well the simulated arms follow what they are told: joint-space trajectories of both arms
// at once through random reachable poses, a Cartesian straight line, the head pan; and that a
// run replays bit for bit for the same seed. Also measures simulation speed.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <random>

#include "robot/hardware/sim_robot.h"
#include "robot/kinematics/forward_kinematics.h"
#include "robot/sim/scene_parser.h"
#include "tests/robot/support/arm_motion.h"
#include "tests/support/seed.h"

namespace slamm::test {
namespace {

using hardware::ArmWaypoint;
using hardware::GripperAction;
using hardware::JointTrajectory;
using hardware::SimRobot;

// A random gripper-down pose over the arm's half of the table, 20-40 cm above it: high
// enough that moving between two of them in joint space touches no object (they stand up
// to 10.5 cm tall).
Eigen::Isometry3d random_pose(std::mt19937& rng, Side side, double table) {
  std::uniform_real_distribution<double> u(0, 1);
  const double y = (side == Side::left ? 1 : -1) * (0.05 + 0.35 * u(rng));
  return gripper_down({0.55 + 0.3 * u(rng), y, table + 0.2 + 0.2 * u(rng)}, -0.5 + u(rng));
}

// Both arms through `n` random poses each (joint-space moves at half the velocity limits).
JointTrajectory random_trajectory(const SimRobot& robot, std::mt19937& rng, int n, double table) {
  JointTrajectory t;
  const robot::RobotState start = robot.world().robot_positions();
  for (Side s : robot::kSides) {
    const robot::ArmModel& arm = robot.model().arm(s);
    JointVector q = s == Side::left ? start.left : start.right;
    for (int k = 0; k < n; ++k) {
      std::optional<JointVector> next;
      while (!next) next = solve(arm, robot.world().T_world_base(), random_pose(rng, s, table), q);
      append_smooth(t.arm(s), arm, q, joint_line(q, *next), 0, 0.5);
      q = *next;
    }
  }
  return t;
}

struct Tracking {
  double worst_joint = 0;     // rad, |measured - commanded| over the run
  double worst_endpoint = 0;  // m, endpoint of measured vs commanded joints
};

// Runs `t` to the end, comparing the measured joints with the trajectory every step.
Tracking follow(SimRobot& robot, const JointTrajectory& t) {
  const robot::RobotState start = robot.world().robot_positions();
  const std::array<hardware::ArmSpline, 2> commanded{
      hardware::ArmSpline(t.arm(Side::left), start.left),
      hardware::ArmSpline(t.arm(Side::right), start.right)};
  const double t0 = robot.time();
  EXPECT_TRUE(robot.send_trajectory(t).ok());
  Tracking out;
  while (robot.poll().running()) {
    robot.step();
    const robot::RobotState q = robot.world().robot_positions();
    for (Side s : robot::kSides) {
      const JointVector& measured = s == Side::left ? q.left : q.right;
      const JointVector wanted = commanded[static_cast<std::size_t>(s)].at(robot.time() - t0).q;
      out.worst_joint = std::max(out.worst_joint, (measured - wanted).cwiseAbs().maxCoeff());
      const robot::ArmModel& arm = robot.model().arm(s);
      out.worst_endpoint =
          std::max(out.worst_endpoint, (robot::endpoint_pose(arm, measured).translation() -
                                        robot::endpoint_pose(arm, wanted).translation())
                                           .norm());
    }
  }
  const hardware::CommandResult r = robot.poll().result;
  EXPECT_TRUE(r.ok()) << to_string(r.error) << ": " << r.detail;
  return out;
}

TEST(SimTracking, BothArmsFollowJointTrajectories) {
  std::mt19937 rng(fresh_seed());
  const sim::Scene scene = sim::default_scene();
  SimRobot robot(scene);
  const JointTrajectory t = random_trajectory(robot, rng, 3, scene.table.height);
  const Tracking tr = follow(robot, t);
  std::printf(
      "[ measure  ] %.1f s of joint trajectories (both arms, half speed): worst joint "
      "lag %.2f mrad, endpoint %.2f mm\n",
      t.duration(), tr.worst_joint * 1e3, tr.worst_endpoint * 1e3);
  // Measured 0.2-1.3 mrad and 0.15-0.65 mm over eight seeds.
  EXPECT_LT(tr.worst_joint, 0.005);
  EXPECT_LT(tr.worst_endpoint, 0.002);
  // At rest at the goal: the servos hold it to well within the goal tolerance.
  robot.advance(0.5);
  const robot::RobotState q = robot.world().robot_positions();
  const double final_error =
      std::max((q.left - t.arm(Side::left).back().q).cwiseAbs().maxCoeff(),
               (q.right - t.arm(Side::right).back().q).cwiseAbs().maxCoeff());
  std::printf("[ measure  ] at rest: %.3f mrad from the goal\n", final_error * 1e3);
  EXPECT_LT(final_error, 1e-3);
}

TEST(SimTracking, EndpointFollowsACartesianLine) {
  const sim::Scene scene = sim::default_scene();
  SimRobot robot(scene);
  const robot::ArmModel& arm = robot.model().arm(Side::left);
  const sim::Pose& T_wb = robot.world().T_world_base();
  const Eigen::Vector3d a(0.55, 0.35, scene.table.height + 0.1), b(0.8, 0.15, a.z());
  const JointVector q0 = robot.world().robot_positions().left;
  const auto qa = solve(arm, T_wb, gripper_down(a), q0);
  ASSERT_TRUE(qa.has_value());
  JointTrajectory to_start;
  append_smooth(to_start.arm(Side::left), arm, q0, joint_line(q0, *qa), 0, 0.5);
  ASSERT_TRUE(run(robot, to_start).ok());
  const auto line = cartesian_line(arm, T_wb, *qa, gripper_down(b));
  ASSERT_TRUE(line.has_value());
  JointTrajectory t;
  append_smooth(t.arm(Side::left), arm, *qa, *line, 0.1);
  ASSERT_TRUE(robot.send_trajectory(t).ok());
  double worst = 0;
  const Eigen::Vector3d u = (b - a).normalized();
  while (robot.poll().running()) {
    robot.step();
    const Eigen::Vector3d p =
        T_wb * robot::endpoint_pose(arm, robot.world().robot_positions().left).translation();
    worst = std::max(worst, ((p - a) - (p - a).dot(u) * u).norm());
  }
  EXPECT_TRUE(robot.poll().result.ok()) << robot.poll().result.detail;
  std::printf("[ measure  ] %.0f cm line at 10 cm/s: endpoint at most %.3f mm off the line\n",
              (b - a).norm() * 100, worst * 1e3);
  EXPECT_LT(worst, 0.0005);  // measured 0.06 mm
}

TEST(SimTracking, HeadPansToTheTarget) {
  const sim::Scene scene = sim::default_scene();
  SimRobot robot(scene);
  ASSERT_TRUE(robot.head_pan(0.6).ok());
  const hardware::CommandResult r = robot.wait(5.0);
  ASSERT_TRUE(r.ok()) << to_string(r.error) << ": " << r.detail;
  robot.advance(0.2);
  std::printf("[ measure  ] head pan at %.4f rad for 0.6 after %.2f s\n",
              robot.joint_state().position.head_pan, robot.time());
  EXPECT_NEAR(robot.joint_state().position.head_pan, 0.6, 0.005);
}

// The same seed gives the same commands and bit-identical physics: a trajectory of both arms,
// the gripper and the head, recorded as the whole MuJoCo state every 10 steps.
TEST(SimTracking, SameSeedReplaysBitForBit) {
  const sim::Scene scene = sim::default_scene();
  const std::uint32_t seed = fresh_seed();
  auto record = [&](std::uint32_t s) {
    std::mt19937 rng(s);
    SimRobot robot(scene);
    std::vector<double> state;
    const auto snapshot = [&] {
      const mjData& d = robot.world().data();
      state.insert(state.end(), d.qpos, d.qpos + robot.world().model().nq);
      state.insert(state.end(), d.qvel, d.qvel + robot.world().model().nv);
    };
    EXPECT_TRUE(robot.send_trajectory(random_trajectory(robot, rng, 2, scene.table.height)).ok());
    while (robot.poll().running()) {
      robot.step(10);
      snapshot();
    }
    EXPECT_TRUE(robot.gripper(Side::left, GripperAction::close).ok());
    EXPECT_TRUE(robot.wait(3).ok());
    EXPECT_TRUE(robot.head_pan(-0.3).ok());
    while (robot.poll().running()) {
      robot.step(10);
      snapshot();
    }
    return state;
  };
  const auto a = record(seed);
  const auto b = record(seed);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  const auto c = record(seed + 1);
  EXPECT_TRUE(a.size() != c.size() ||
              std::memcmp(a.data(), c.data(), a.size() * sizeof(double)) != 0)
      << "another seed should give another run";
}

TEST(SimTracking, SimulationSpeed) {
  std::mt19937 rng(fresh_seed());
  const sim::Scene scene = sim::default_scene();
  SimRobot robot(scene);
  const auto rate = [&](auto&& run) {
    const double sim0 = robot.time();
    const auto t0 = std::chrono::steady_clock::now();
    run();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return (robot.time() - sim0) / robot.world().timestep() / wall;
  };
  const double idle = rate([&] { robot.step(2000); });
  const JointTrajectory t = random_trajectory(robot, rng, 3, scene.table.height);
  const double moving = rate([&] { EXPECT_TRUE(run(robot, t).ok()); });
  std::printf(
      "[ measure  ] physics steps/s (2 ms each; this build): %.0f holding still, %.0f "
      "following a trajectory with both arms\n",
      idle, moving);
  RecordProperty("steps_per_second_idle", std::to_string(idle));
  RecordProperty("steps_per_second_moving", std::to_string(moving));
}

}  // namespace
}  // namespace slamm::test
