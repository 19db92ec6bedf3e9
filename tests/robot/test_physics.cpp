// The MuJoCo world built from the default scene: objects rest still, a probe poke moves only
// its target, decals are not physical, and the same scene and commands replay bit for bit.
#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <string>

#include "robot/sim/physics_world.h"
#include "robot/sim/probe_motion.h"
#include "robot/sim/scene_parser.h"
#include "robot/sim/shape_geometry.h"

namespace slamm::sim {
namespace {

constexpr double kPokeSpeed = 0.1;  // m/s, a slow, careful push

int steps_for(const PhysicsWorld& world, double seconds) {
  return static_cast<int>(std::lround(seconds / world.timestep()));
}

double extent_along(const SceneObject& o, const Eigen::Vector3d& u) {
  double hi = -1e9;
  for (const Part& p : o.parts) {
    hi = std::max(hi, support_point(p.shape, o.T_world_object * p.T_object_part, u).dot(u));
  }
  return hi;
}

// The poke DESIGN.md describes, pushing away from Baxter (+x): start 3 cm before the object's
// near side at half its height, end 2 cm past its centre.
struct PokeLine {
  Eigen::Vector3d start, end;
};
PokeLine poke_line(const Scene& scene, const SceneObject& o, double probe_radius) {
  const Eigen::Vector3d c = o.T_world_object.translation();
  const double near_x = -extent_along(o, -Eigen::Vector3d::UnitX());
  const double top = extent_along(o, Eigen::Vector3d::UnitZ());
  const double z = (scene.table.height + top) / 2;
  return {{near_x - probe_radius - 0.03, c.y(), z}, {c.x() + 0.02, c.y(), z}};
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
  // Nothing but objects on the table is in contact: the parked probe touches nothing.
  const int probe_body = mj_name2id(&world.model(), mjOBJ_BODY, kProbeBodyName);
  for (int c = 0; c < world.data().ncon; ++c) {
    const mjContact& con = world.data().contact[c];
    EXPECT_NE(world.model().geom_bodyid[con.geom1], probe_body);
    EXPECT_NE(world.model().geom_bodyid[con.geom2], probe_body);
  }
}

class PokeEachObject : public testing::TestWithParam<std::size_t> {};

TEST_P(PokeEachObject, MovesTheTargetAndNothingElse) {
  const Scene scene = default_scene();
  PhysicsWorld world(scene);
  const std::size_t target = GetParam();
  const auto before = world.object_poses();
  const PokeLine line = poke_line(scene, scene.objects[target], world.options().probe.radius);
  poke(world, line.start, line.end, kPokeSpeed);
  world.step(steps_for(world, 1.0));  // let everything come to rest
  for (std::size_t i = 0; i < world.object_count(); ++i) {
    const double moved = (world.object_pose(i).translation() - before[i].translation()).norm();
    std::printf("poke %-15s: %-15s moved %8.2f mm\n", world.object_name(target).c_str(),
                world.object_name(i).c_str(), moved * 1e3);
    if (i == target) {
      EXPECT_GE(moved, 0.02) << world.object_name(i);
    } else {
      EXPECT_LT(moved, 0.002) << world.object_name(i);
    }
  }
  EXPECT_EQ(world.probe_position(), world.options().probe.park_position);
}

INSTANTIATE_TEST_SUITE_P(DefaultScene, PokeEachObject, testing::Range<std::size_t>(0, 6),
                         [](const testing::TestParamInfo<std::size_t>& param) {
                           return default_scene().objects[param.param].name;
                         });

// A push through the centre of a symmetric object moves it straight (MuJoCo's default pyramidal
// friction cone slid them 16-22 mm sideways; see mjcf_writer.cpp).
TEST(Physics, ACentredPokeOfASymmetricObjectGoesStraight) {
  const Scene scene = default_scene();
  for (const char* name : {"yellow_button", "green_android", "yellow_figure"}) {
    PhysicsWorld world(scene);
    const std::size_t i = *world.find_object(name);
    const PokeLine line = poke_line(scene, scene.objects[i], world.options().probe.radius);
    poke(world, line.start, line.end, kPokeSpeed);
    world.step(steps_for(world, 0.5));
    const Eigen::Vector3d moved =
        world.object_pose(i).translation() - scene.objects[i].T_world_object.translation();
    EXPECT_GT(moved.x(), 0.02) << name;
    EXPECT_LT(std::abs(moved.y()), 1e-3) << name;
  }
}

TEST(Physics, DecalsHaveNoPhysicsBody) {
  const Scene scene = default_scene();
  const PhysicsWorld world(scene);
  const mjModel& m = world.model();
  // world + one body per object + the probe; floor + table (top, 4 legs) + parts + probe.
  EXPECT_EQ(m.nbody, 1 + static_cast<int>(scene.objects.size()) + 1);
  int parts = 0;
  for (const SceneObject& o : scene.objects) parts += static_cast<int>(o.parts.size());
  EXPECT_EQ(m.ngeom, 1 + 5 + parts + 1);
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

TEST(Physics, SameSceneAndCommandsReplayBitForBit) {
  const Scene scene = default_scene();
  auto run = [&] {
    PhysicsWorld world(scene);
    std::vector<double> trajectory;
    for (std::size_t target : {4u, 5u}) {
      const PokeLine line = poke_line(scene, scene.objects[target], world.options().probe.radius);
      world.set_probe_position(line.start);
      for (int k = 0; k < 20; ++k) {
        move_probe_to(world, line.start + (line.end - line.start) * ((k + 1) / 20.0), kPokeSpeed);
        const mjData& d = world.data();
        trajectory.insert(trajectory.end(), d.qpos, d.qpos + world.model().nq);
        trajectory.insert(trajectory.end(), d.qvel, d.qvel + world.model().nv);
      }
      world.park_probe();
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
