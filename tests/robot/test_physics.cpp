// The MuJoCo world built from the default scene: objects rest still beside the robot holding
// its neutral pose, decals are not physical, objects keep their mass and friction, and the same
// scene and commands replay bit for bit. Pokes and grasps with the arm: test_sim_arm_poke.cpp
// and test_sim_grasp.cpp.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "robot/sim/physics_world.h"
#include "robot/sim/scene_parser.h"

namespace slamm::sim {
namespace {

int steps_for(const PhysicsWorld& world, double seconds) {
  return static_cast<int>(std::lround(seconds / world.timestep()));
}

bool is_robot_geom(const mjModel& m, int geom) {
  return std::string(mj_id2name(&m, mjOBJ_GEOM, geom)).starts_with("robot/");
}

TEST(Physics, ObjectsRestStillOnTheTable) {
  const Scene scene = default_scene();
  PhysicsWorld world(scene);
  const auto before = world.object_poses();
  const auto t0 = std::chrono::steady_clock::now();
  const int steps = steps_for(world, 2.0);
  world.step(steps);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (std::size_t i = 0; i < world.object_count(); ++i) {
    const Pose after = world.object_pose(i);
    const double moved = (after.translation() - before[i].translation()).norm();
    const double turned =
        Eigen::AngleAxisd(before[i].linear().transpose() * after.linear()).angle();
    EXPECT_LT(moved, 1e-3) << world.object_name(i);
    EXPECT_LT(turned, 1e-3) << world.object_name(i);
    RecordProperty(world.object_name(i) + "_drift_um", std::to_string(moved * 1e6));
    std::printf("resting drift over 2 s: %-15s %8.1f um  %8.2e rad\n", world.object_name(i).c_str(),
                moved * 1e6, turned);
  }
  std::printf("%d steps in %.3f s: %.0f steps/s (this build)\n", steps, wall, steps / wall);
  // Nothing but objects on the table is in contact: the robot at its neutral pose touches
  // nothing, and holds that pose.
  for (int c = 0; c < world.data().ncon; ++c) {
    const mjContact& con = world.data().contact[c];
    EXPECT_FALSE(is_robot_geom(world.model(), con.geom1));
    EXPECT_FALSE(is_robot_geom(world.model(), con.geom2));
  }
  const robot::RobotState q = world.robot_positions();
  const robot::RobotState neutral = neutral_robot_state(world.robot());
  EXPECT_LT((q.left - neutral.left).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_LT((q.right - neutral.right).cwiseAbs().maxCoeff(), 1e-4);
}

TEST(Physics, DecalsHaveNoPhysicsBody) {
  const Scene scene = default_scene();
  const PhysicsWorld world(scene);
  const mjModel& m = world.model();
  // world + one body per object + one per robot link; floor + table (top, 4 legs) + parts +
  // the robot's collision shapes.
  const robot::RobotDescription& robot = world.robot().description();
  EXPECT_EQ(m.nbody, 1 + static_cast<int>(scene.objects.size() + robot.links.size()));
  int parts = 0, shapes = 0;
  for (const SceneObject& o : scene.objects) parts += static_cast<int>(o.parts.size());
  for (const robot::LinkDesc& l : robot.links) shapes += static_cast<int>(l.collision.size());
  EXPECT_EQ(m.ngeom, 1 + 5 + parts + shapes);
  for (const Decal& d : scene.decals) {
    EXPECT_FALSE(world.find_object(d.name).has_value());
    EXPECT_EQ(world.mjcf().find(d.name), std::string::npos) << d.name;
    for (int g = 0; g < m.ngeom; ++g) {
      EXPECT_EQ(std::string(mj_id2name(&m, mjOBJ_GEOM, g)).find(d.name), std::string::npos);
    }
  }
}

TEST(Physics, ObjectsCarryTheirMassAndFriction) {
  const Scene scene = default_scene();
  const PhysicsWorld world(scene);
  const mjModel& m = world.model();
  for (const SceneObject& o : scene.objects) {
    const int body = mj_name2id(&m, mjOBJ_BODY, object_body_name(o.name).c_str());
    ASSERT_GE(body, 0) << o.name;
    EXPECT_NEAR(m.body_mass[body], o.mass, 1e-9) << o.name;
    const int geom = m.body_geomadr[body];
    EXPECT_DOUBLE_EQ(m.geom_friction[3 * geom], o.friction) << o.name;
    EXPECT_TRUE(world.object_pose(*world.find_object(o.name)).isApprox(o.T_world_object, 1e-12));
  }
  EXPECT_EQ(m.opt.timestep, 0.002);
}

// Servo targets that swing the left arm down over the table and back: the same scene and the
// same targets give the same state, bit for bit.
TEST(Physics, SameSceneAndCommandsReplayBitForBit) {
  const Scene scene = default_scene();
  auto run = [&] {
    PhysicsWorld world(scene);
    RobotTargets targets = world.robot_targets();
    std::vector<double> trajectory;
    for (int k = 0; k < 1000; ++k) {
      const double s = 0.5 - 0.5 * std::cos(2 * std::numbers::pi * k / 1000.0);
      targets.position.left[1] = -0.55 + 0.6 * s;  // s1 lowers the arm
      targets.position.left[3] = 0.75 + 0.5 * s;   // e1
      world.set_robot_targets(targets);
      world.step();
      const mjData& d = world.data();
      trajectory.insert(trajectory.end(), d.qpos, d.qpos + world.model().nq);
      trajectory.insert(trajectory.end(), d.qvel, d.qvel + world.model().nv);
    }
    return trajectory;
  };
  const auto a = run();
  const auto b = run();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace slamm::sim
