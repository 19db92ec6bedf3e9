// GraspFollower on Baxter's kinematics with fresh random joints: the first frame of a carry
// anchors the object in the hand; as the arm moves the prediction keeps the object where it is
// in the hand, whatever the head's pan (the hand is placed through the camera's pose); when no
// arm holds it, there is no prediction and the next carry anchors afresh; the direction the
// fingers closed along stays known in the object's frame.
#include <gtest/gtest.h>

#include <random>

#include "host/pipeline/grasp_follower.h"
#include "tests/support/seed.h"

namespace slamm {
namespace {

robot::JointVector random_joints(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  robot::JointVector q;
  for (int i = 0; i < q.size(); ++i) q[i] = u(rng);
  return q;
}

TEST(GraspFollower, TheObjectStaysWhereItIsInTheHandWhateverTheArmAndTheHeadDo) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<double> u(-1, 1);
  const robot::RobotModel model = robot::baxter_model();
  GraspFollower follower(model);
  // SLAM's world is the robot's base frame moved somewhere.
  Pose world_from_base = Pose::Identity();
  world_from_base.linear() = Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  world_from_base.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  robot::RobotState joints;
  joints.right = random_joints(rng);
  joints.head_pan = 0.5 * u(rng);
  const auto camera = [&] { return Pose(world_from_base * robot::head_rgbd_pose(model.head(), joints.head_pan)); };
  const auto hand = [&] { return Pose(world_from_base * robot::endpoint_pose(model.arm(robot::Side::right), joints.right)); };

  Pose object = hand() * Eigen::Translation3d(0.01, -0.005, 0.02);  // the fingers hold it off centre
  const auto first = follower.predict(robot::Side::right, camera(), joints, object);
  ASSERT_TRUE(first.has_value());
  EXPECT_TRUE(first->isApprox(object, 1e-9)) << "the first frame anchors it where it is";
  const Pose hand_from_object = hand().inverse() * object;

  for (int frame = 0; frame < 5; ++frame) {
    joints.right = random_joints(rng);
    joints.head_pan = 0.5 * u(rng);
    const auto p = follower.predict(robot::Side::right, camera(), joints, Pose::Identity());
    ASSERT_TRUE(p.has_value());
    EXPECT_TRUE((hand().inverse() * *p).isApprox(hand_from_object, 1e-9)) << "frame " << frame;
    follower.update(*p);
  }
  // E found it 3 mm further along the fingers: the hand keeps it there from now on.
  object = hand() * hand_from_object * Eigen::Translation3d(0, 0.003, 0);
  follower.update(object);
  const Pose moved_in_hand = hand().inverse() * object;
  joints.right = random_joints(rng);
  EXPECT_TRUE((hand().inverse() * *follower.predict(robot::Side::right, camera(), joints, Pose::Identity()))
                  .isApprox(moved_in_hand, 1e-9));

  // The fingers' closing axis (the hand's y) in the object's frame, as the hand last held it.
  const Eigen::Vector3d closing = moved_in_hand.linear().transpose() * Eigen::Vector3d::UnitY();
  ASSERT_TRUE(follower.closing_in_object().has_value());
  EXPECT_TRUE(follower.closing_in_object()->isApprox(closing, 1e-9));

  // Let go: no prediction, and the next carry anchors where the object is then; the closing
  // axis stays known (a regrasp closes across it).
  EXPECT_FALSE(follower.predict(std::nullopt, camera(), joints, object).has_value());
  ASSERT_TRUE(follower.closing_in_object().has_value());
  EXPECT_TRUE(follower.closing_in_object()->isApprox(closing, 1e-9));
  const Pose elsewhere = Eigen::Translation3d(0.3, 0, 0) * object;
  EXPECT_TRUE(follower.predict(robot::Side::right, camera(), joints, elsewhere)->isApprox(elsewhere, 1e-9));
}

}  // namespace
}  // namespace slamm
