// The robot's self-mask (host/verify/robot_self_mask.h): rendered from the joint state alone,
// it covers every pixel where the full simulated frame shows a robot link, and nothing far from
// the robot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "host/sim/render_world.h"
#include "host/verify/robot_self_mask.h"
#include "robot/kinematics/ik.h"
#include "tests/host/sim_render_test_helpers.h"
#include "tests/support/gpu_test.h"

namespace slamm {
namespace {

using test_sim::small_scene;

TEST(RobotPixels, MarksRobotIdsAndDilatesWithTheNearestLinkDepth) {
  Image<std::uint32_t> ids(20, 10, 0u);
  Image<float> depth(20, 10, 2.0f);
  ids.at(5, 5) = robot_mask_id(3);
  depth.at(5, 5) = 0.8004f;
  ids.at(6, 5) = robot_mask_id(4);
  depth.at(6, 5) = 0.9f;
  ids.at(15, 5) = object_mask_id(0);
  ids.at(15, 2) = decal_mask_id(0);
  const auto none = robot_pixels(ids, depth, 0);
  EXPECT_EQ(std::count_if(none.pixels.begin(), none.pixels.end(), [](std::uint32_t v) { return v != 0; }), 2);
  EXPECT_EQ(none.at(5, 5), 801u) << "mm, rounded up";
  EXPECT_EQ(none.at(6, 5), 900u);
  const auto grown = robot_pixels(ids, depth, 2);
  EXPECT_EQ(grown.at(3, 5), 801u);
  EXPECT_EQ(grown.at(6, 5), 801u) << "the nearest link within the dilation";
  EXPECT_EQ(grown.at(8, 5), 900u);
  EXPECT_EQ(grown.at(5, 3), 801u);
  EXPECT_EQ(grown.at(9, 5), 0u);
  EXPECT_EQ(grown.at(15, 5), 0u);
  EXPECT_THROW(robot_pixels(ids, Image<float>(10, 10, 1.0f), 2), std::invalid_argument);
}

class RobotSelfMaskGpu : public test::GpuTest {
 protected:
  robot::RobotModel baxter = robot::baxter_model();
};

TEST_F(RobotSelfMaskGpu, CoversTheRobotOfTheFullFrame) {
  sim::Scene scene = small_scene();
  scene.camera.noise = test_sim::no_noise();
  SimState state = initial_sim_state(scene);
  // The left gripper pointing down 20 cm above the middle of the table: the arm crosses the view.
  sim::Pose target = sim::Pose::Identity();
  target.linear() = Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix();
  target.translation() = scene.T_world_torso.inverse() * Eigen::Vector3d(0.75, 0.15, 1.0);
  const auto ik = robot::solve_ik(baxter.arm(robot::Side::left), target, state.robot.left);
  ASSERT_TRUE(ik.solved());
  state.robot.left = ik.q;

  SceneRenderer full(context(), scene, baxter);
  const SimFrame frame = full.render(state);
  RobotSelfMask self(context(), scene, baxter, /*dilate_px=*/0);
  const auto mask = self.render(state.robot, full.head_camera_pose(state.robot.head_pan));
  std::size_t robot = 0, missed = 0, extra = 0, wrong_depth = 0;
  for (std::size_t i = 0; i < mask.pixels.size(); ++i) {
    const bool is_robot = frame.mask.pixels[i] >= robot_mask_id(0);
    robot += is_robot;
    missed += is_robot && mask.pixels[i] == 0u;
    // Undilated, each robot pixel holds the link's depth where the full frame sees it (mm).
    const double mm = 1000.0 * static_cast<double>(frame.depth_ideal.pixels[i]);
    wrong_depth += is_robot && std::abs(static_cast<double>(mask.pixels[i]) - mm) > 1.0;
    extra += !is_robot && mask.pixels[i] != 0u;  // links behind an object, hidden in the full frame
  }
  EXPECT_GT(robot, 200u) << "the reaching arm must be in view";
  EXPECT_EQ(missed, 0u);
  EXPECT_EQ(wrong_depth, 0u);
  EXPECT_LT(extra, robot / 4);
}

}  // namespace
}  // namespace slamm
