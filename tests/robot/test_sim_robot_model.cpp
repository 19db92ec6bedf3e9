// The robot in the MuJoCo model: its joints sit where slamm_robot's forward kinematics puts
// them, the actuators carry the description's limits, and the neutral robot touches nothing.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/sampling.h"
#include "robot/kinematics/transforms.h"
#include "robot/sim/physics_world.h"
#include "robot/sim/scene_parser.h"
#include "tests/support/seed.h"

namespace slamm::sim {
namespace {

using robot::Side;

Pose body_pose(const PhysicsWorld& world, const std::string& link) {
  const int b = mj_name2id(&world.model(), mjOBJ_BODY, robot_body_name(link).c_str());
  EXPECT_GE(b, 0) << link;
  const mjData& d = world.data();
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(d.xpos[3 * b], d.xpos[3 * b + 1], d.xpos[3 * b + 2]);
  T.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d.xmat + 9 * b);
  return T;
}

// MuJoCo's own kinematics (mj_forward) of every link at random in-limit configurations against
// slamm_robot's FK placed at the scene's robot pose.
TEST(SimRobotModel, MujocoLinkPosesMatchForwardKinematics) {
  std::mt19937 rng(test::fresh_seed());
  const Scene scene = default_scene();
  PhysicsWorld world(scene);
  const robot::RobotModel& m = world.robot();
  double worst_endpoint = 0, worst_link = 0, worst_rotation = 0;
  for (int n = 0; n < 100; ++n) {
    robot::RobotState q;
    q.left = robot::random_configuration(m.arm(Side::left), rng);
    q.right = robot::random_configuration(m.arm(Side::right), rng);
    q.head_pan = std::uniform_real_distribution<double>(-1.5, 1.5)(rng);
    q.gripper = {std::uniform_real_distribution<double>(0, 0.02)(rng),
                 std::uniform_real_distribution<double>(0, 0.02)(rng)};
    world.place_robot(q);
    for (Side s : robot::kSides) {
      const robot::ArmModel& arm = m.arm(s);
      const Pose fk =
          scene.T_world_torso * robot::endpoint_pose(arm, s == Side::left ? q.left : q.right);
      const Pose mj = body_pose(world, arm.endpoint_link);
      worst_endpoint = std::max(worst_endpoint, (fk.translation() - mj.translation()).norm());
      worst_rotation = std::max(worst_rotation, robot::rotation_distance(fk.linear(), mj.linear()));
    }
    const std::vector<Pose> links = world.robot_link_poses();
    for (std::size_t l = 0; l < links.size(); ++l) {
      const Pose mj = body_pose(world, m.description().links[l].name);
      worst_link = std::max(worst_link, (links[l].translation() - mj.translation()).norm());
      worst_rotation =
          std::max(worst_rotation, robot::rotation_distance(links[l].linear(), mj.linear()));
    }
  }
  std::printf(
      "[ measure  ] MuJoCo vs FK, 100 random configurations: endpoint %.3g m, any link "
      "%.3g m, rotation %.3g rad\n",
      worst_endpoint, worst_link, worst_rotation);
  EXPECT_LT(worst_endpoint, 1e-3);
  EXPECT_LT(worst_link, 1e-3);
  EXPECT_LT(worst_rotation, 1e-6);
}

// Every movable joint of the description is a MuJoCo joint of the right kind with the
// description's range, driven by a position actuator whose ctrlrange is that range and whose
// force is bounded by the joint's effort: both arms (7 hinges each), the head pan (hinge) and
// the two fingers of each gripper (slides).
TEST(SimRobotModel, JointsAndActuatorsCarryTheDescriptionsLimits) {
  const PhysicsWorld world(default_scene());
  const mjModel& m = world.model();
  const robot::RobotDescription& d = world.robot().description();
  int hinges = 0, slides = 0;
  for (const robot::JointDesc& jd : d.joints) {
    const std::string name = robot_joint_name(jd.name);
    const int j = mj_name2id(&m, mjOBJ_JOINT, name.c_str());
    const int a = mj_name2id(&m, mjOBJ_ACTUATOR, name.c_str());
    if (jd.type == robot::JointType::fixed) {
      EXPECT_LT(j, 0) << name;
      continue;
    }
    ASSERT_GE(j, 0) << name;
    ASSERT_GE(a, 0) << name;
    (jd.type == robot::JointType::revolute ? hinges : slides)++;
    EXPECT_EQ(m.jnt_type[j], jd.type == robot::JointType::revolute ? mjJNT_HINGE : mjJNT_SLIDE);
    EXPECT_TRUE(m.jnt_limited[j]) << name;
    EXPECT_DOUBLE_EQ(m.jnt_range[2 * j], jd.limits.lower) << name;
    EXPECT_DOUBLE_EQ(m.jnt_range[2 * j + 1], jd.limits.upper) << name;
    EXPECT_EQ(m.actuator_trnid[2 * a], j) << name;
    EXPECT_TRUE(m.actuator_ctrllimited[a]) << name;
    EXPECT_DOUBLE_EQ(m.actuator_ctrlrange[2 * a], jd.limits.lower) << name;
    EXPECT_DOUBLE_EQ(m.actuator_ctrlrange[2 * a + 1], jd.limits.upper) << name;
    EXPECT_TRUE(m.actuator_forcelimited[a]) << name;
    EXPECT_DOUBLE_EQ(m.actuator_forcerange[2 * a + 1], jd.limits.effort) << name;
    EXPECT_GT(m.actuator_gainprm[mjNGAIN * a], 0) << name;  // kp
  }
  EXPECT_EQ(hinges, 2 * robot::kArmDof + 1);  // two arms and the head pan
  EXPECT_EQ(slides, 4);                       // two fingers per gripper
  EXPECT_EQ(m.nu, hinges + slides);
}

// The base stands where the scene places the torso, and the grippers' fingers open and close
// symmetrically (the mimic finger follows the commanded one).
TEST(SimRobotModel, RobotStandsAtTheScenesPlacementWithMirroredFingers) {
  const Scene scene = default_scene();
  PhysicsWorld world(scene);
  EXPECT_TRUE(body_pose(world, "base").isApprox(scene.T_world_torso, 1e-12));
  robot::RobotState q = neutral_robot_state(world.robot());
  q.gripper = {0.012, 0.004};
  world.place_robot(q);
  const robot::RobotDescription& d = world.robot().description();
  for (Side s : robot::kSides) {
    const auto k = static_cast<std::size_t>(s);
    const mjModel& m = world.model();
    const int finger =
        mj_name2id(&m, mjOBJ_JOINT, robot_joint_name(d.gripper(s).finger_joint).c_str());
    const int mimic =
        mj_name2id(&m, mjOBJ_JOINT, robot_joint_name(d.gripper(s).mimic_joint).c_str());
    EXPECT_DOUBLE_EQ(world.data().qpos[m.jnt_qposadr[finger]], q.gripper[k]);
    EXPECT_DOUBLE_EQ(world.data().qpos[m.jnt_qposadr[mimic]], -q.gripper[k]);
  }
  EXPECT_DOUBLE_EQ(world.robot_positions().gripper[1], 0.004);
}

}  // namespace
}  // namespace slamm::sim
