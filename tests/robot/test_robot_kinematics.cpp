// Forward kinematics: the published q = 0 hand position, the URDF chain against the
// independent published DH chain at random configurations, the whole-tree poses against the
// arm chains, the geometric Jacobian against finite differences, and the head camera.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "robot/kinematics/dh_chain.h"
#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/jacobian.h"
#include "robot/kinematics/robot_model.h"
#include "robot/kinematics/sampling.h"
#include "robot/kinematics/transforms.h"
#include "tests/support/random.h"

namespace slamm::robot {
namespace {

// baxter.md section 3: "At q=0 the left hand is at (0.7975, 0.9925, 0.321) in the torso
// frame" - the <side>_hand link (wrist + 0.11355 along z), not the gripper endpoint; the
// base frame is the torso frame (torso_t0 is the identity).
TEST(RobotKinematics, HandAtZeroIsThePublishedPosition) {
  const RobotModel m = baxter_model();
  const Eigen::Vector3d left = hand_pose(m.arm(Side::left), JointVector::Zero()).translation();
  const Eigen::Vector3d right = hand_pose(m.arm(Side::right), JointVector::Zero()).translation();
  const Eigen::Vector3d published(0.7975, 0.9925, 0.321);
  std::printf("[ measure  ] q=0 left hand (%.5f, %.5f, %.5f) m, %.3f mm from the published point\n",
              left.x(), left.y(), left.z(), 1e3 * (left - published).norm());
  EXPECT_LT((left - published).norm(), 1e-3);
  EXPECT_LT((right - Eigen::Vector3d(0.7975, -0.9925, 0.321)).norm(), 1e-3);
  // The gripper endpoint lies finger_length + 0.045 = 0.12 m further along the hand's z.
  const ArmFrames f = arm_frames(m.arm(Side::left), JointVector::Zero());
  EXPECT_TRUE(f.endpoint.translation().isApprox(
      f.hand.translation() + 0.12 * f.hand.linear().col(2), 1e-12));
  EXPECT_TRUE(f.endpoint.linear().isApprox(f.hand.linear(), 1e-12));
}

// Two independent models of the arm: the URDF joint chain and the DH table of Ju et al. They
// differ only by the DH table's rounding of 0.102 + 0.26242 to 0.36435 (0.07 mm).
TEST(RobotKinematics, DhChainAgreesWithUrdfChain) {
  std::mt19937 rng(test::fresh_seed());
  const RobotModel m = baxter_model();
  double worst_position = 0, worst_rotation = 0, worst_axis = 0, worst_axis_offset = 0;
  for (Side s : kSides) {
    const ArmModel& arm = m.arm(s);
    for (int n = 0; n < 200; ++n) {
      const JointVector q = random_configuration(arm, rng);
      const Eigen::Isometry3d urdf = hand_pose(arm, q);
      const Eigen::Isometry3d dh = dh_tool_pose(arm.dh, q);
      worst_position = std::max(worst_position, (urdf.translation() - dh.translation()).norm());
      worst_rotation = std::max(worst_rotation, rotation_distance(urdf.linear(), dh.linear()));
      // Joint i turns about DH z_{i-1}: same direction, and the URDF joint origin on that line.
      const auto frames = dh_frames(arm.dh, q);
      const ArmFrames f = arm_frames(arm, q);
      for (std::size_t i = 0; i < kArmDof; ++i) {
        const Eigen::Isometry3d dh_prev = i == 0 ? arm.dh.base : frames[i - 1];
        const Eigen::Isometry3d joint =
            i == 0 ? arm.mount * arm.origins[0] : f.links[i - 1] * arm.origins[i];
        const Eigen::Vector3d z = dh_prev.linear().col(2);
        worst_axis = std::max(worst_axis, (joint.linear() * arm.axes[i] - z).norm());
        worst_axis_offset = std::max(worst_axis_offset,
                                     (joint.translation() - dh_prev.translation()).cross(z).norm());
      }
    }
  }
  std::printf(
      "[ measure  ] DH vs URDF over 400 configurations: hand %.4f mm, %.2g rad; axes %.2g, %.4f mm "
      "off\n",
      1e3 * worst_position, worst_rotation, worst_axis, 1e3 * worst_axis_offset);
  EXPECT_LT(worst_position, 1e-4);
  EXPECT_LT(worst_rotation, 1e-9);
  EXPECT_LT(worst_axis, 1e-9);
  EXPECT_LT(worst_axis_offset, 1e-4);
}

TEST(RobotKinematics, TreePosesAgreeWithTheChains) {
  std::mt19937 rng(test::fresh_seed());
  const RobotModel m = baxter_model();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 20; ++n) {
    RobotState state;
    state.left = random_configuration(m.arm(Side::left), rng);
    state.right = random_configuration(m.arm(Side::right), rng);
    state.head_pan =
        m.head().limits.lower + u(rng) * (m.head().limits.upper - m.head().limits.lower);
    state.gripper = {0.02 * u(rng), 0.02 * u(rng)};
    const auto poses = link_poses(m, state);
    const auto pose_of = [&](const std::string& link) { return poses[*m.link_index(link)]; };
    for (Side s : kSides) {
      const ArmModel& arm = m.arm(s);
      const ArmFrames f = arm_frames(arm, s == Side::left ? state.left : state.right);
      for (std::size_t i = 0; i < kArmDof; ++i)
        EXPECT_TRUE(pose_of(arm.link_names[i]).isApprox(f.links[i], 1e-12)) << arm.link_names[i];
      EXPECT_TRUE(pose_of(arm.hand_link).isApprox(f.hand, 1e-12));
      EXPECT_TRUE(pose_of(arm.endpoint_link).isApprox(f.endpoint, 1e-12));
      // The r finger mirrors the l finger about the gripper base.
      const std::string side = to_string(s);
      const Eigen::Isometry3d base = pose_of(side + "_gripper_base");
      const double l = (base.inverse() * pose_of(side + "_gripper_l_finger")).translation().y();
      const double r = (base.inverse() * pose_of(side + "_gripper_r_finger")).translation().y();
      EXPECT_NEAR(l + r, 0.0, 1e-12);
      EXPECT_NEAR(l - r, 2 * state.gripper[static_cast<std::size_t>(s)] - 0.003,
                  1e-12);  // slot 2: 1.5 mm inward each
    }
    EXPECT_TRUE(pose_of("head_camera").isApprox(head_camera_pose(m.head(), state.head_pan), 1e-12));
    EXPECT_TRUE(pose_of("head_camera_optical")
                    .isApprox(head_camera_optical_pose(m.head(), state.head_pan), 1e-12));
  }
}

TEST(RobotKinematics, JacobianMatchesFiniteDifferences) {
  std::mt19937 rng(test::fresh_seed());
  const RobotModel m = baxter_model();
  std::normal_distribution<double> g(0.0, 0.1);
  const double h = 1e-6;
  double worst = 0;
  for (Side s : kSides) {
    const ArmModel& arm = m.arm(s);
    for (int n = 0; n < 50; ++n) {
      const JointVector q = random_configuration(arm, rng);
      // A random tool as well as the endpoint: the Jacobian must hold for any tool frame.
      Eigen::Isometry3d tool = arm.endpoint;
      if (n % 2) tool = origin_transform({g(rng), g(rng), g(rng)}, {g(rng), g(rng), g(rng)});
      const Jacobian j = geometric_jacobian(arm, q, tool);
      Jacobian fd;
      for (int i = 0; i < kArmDof; ++i) {
        JointVector qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const Eigen::Isometry3d tp = tool_pose(arm, qp, tool), tm = tool_pose(arm, qm, tool);
        fd.col(i).head<3>() = (tp.translation() - tm.translation()) / (2 * h);
        fd.col(i).tail<3>() = rotation_error(tp.linear(), tm.linear()) / (2 * h);
      }
      worst = std::max(worst, (j - fd).cwiseAbs().maxCoeff());
      Jacobian j2;
      EXPECT_TRUE(
          tool_pose_and_jacobian(arm, q, tool, j2).isApprox(tool_pose(arm, q, tool), 1e-12));
      EXPECT_EQ(j2, j);
    }
  }
  std::printf("[ measure  ] Jacobian vs central differences (h = 1e-6): max |difference| %.2g\n",
              worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(RobotKinematics, HeadCameraLooksForwardAndDownAndPans) {
  const RobotModel m = baxter_model();
  const HeadModel& head = m.head();
  // Pan 0: head_pan at (0.06, 0, 0.686), the camera 0.12839 ahead and 0.06368 above it.
  const Eigen::Isometry3d c0 = head_camera_optical_pose(head, 0.0);
  EXPECT_TRUE(c0.translation().isApprox(Eigen::Vector3d(0.18839, 0, 0.74968), 1e-12));
  EXPECT_TRUE(head_camera_pose(head, 0.0).translation().isApprox(c0.translation(), 1e-15));
  // Optical: z forward and down by 1.75057 - pi/2 (10.3 deg), x to the robot's right, y down.
  const double tilt = 1.75057 - std::numbers::pi / 2;
  EXPECT_TRUE(
      c0.linear().col(2).isApprox(Eigen::Vector3d(std::cos(tilt), 0, -std::sin(tilt)), 1e-12));
  EXPECT_TRUE(c0.linear().col(0).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
  EXPECT_LT(c0.linear().col(1).z(), -0.9);
  // Panning turns the camera about the torso's vertical pan axis.
  const double pan = 0.7;
  const Eigen::Isometry3d cp = head_camera_optical_pose(head, pan);
  const Eigen::AngleAxisd turn(pan, Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d axis_point(0.06, 0, 0);
  EXPECT_TRUE(
      (cp.translation() - axis_point).isApprox(turn * (c0.translation() - axis_point), 1e-12));
  EXPECT_TRUE(cp.linear().isApprox(turn * c0.linear(), 1e-12));
}

// The RGB-D sensor slamm records with (head.rgbd_optical: what the simulator renders from and
// the planner shows objects to) sits where the URDF's head camera is, but looks 58.55 deg down
// at the table - at (0.72, 0, -0.12) in the torso frame - and turns with the head.
TEST(RobotKinematics, RgbdCameraLooksDownAtTheTableAndPansWithTheHead) {
  const RobotModel m = baxter_model();
  const HeadModel& head = m.head();
  const Eigen::Isometry3d r0 = head_rgbd_pose(head, 0.0);
  EXPECT_LT((r0.translation() - head_camera_optical_pose(head, 0.0).translation()).norm(), 1e-3);
  const Eigen::Vector3d view = (Eigen::Vector3d(0.72, 0, -0.12) - r0.translation()).normalized();
  EXPECT_TRUE(r0.linear().col(2).isApprox(view, 1e-6)) << r0.linear().col(2).transpose();
  EXPECT_NEAR(std::asin(-r0.linear()(2, 2)) * 180 / std::numbers::pi, 58.55, 0.01);
  EXPECT_TRUE(r0.linear().col(0).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));  // x: right
  EXPECT_LT(r0.linear().col(1).z(), -0.5);                                     // y: down
  const double pan = -0.4;
  const Eigen::AngleAxisd turn(pan, Eigen::Vector3d::UnitZ());
  EXPECT_TRUE(head_rgbd_pose(head, pan).linear().isApprox(turn * r0.linear(), 1e-12));
}

}  // namespace
}  // namespace slamm::robot
