// The paper's white sheet on the desk is a decal: texture on the table top, no geometry and no
// physics body, so no poke can move it (the paper's verification step rejects it for exactly
// that). The object nearest the sheet is poked on the simulated robot (the planner's plan,
// executed through the hardware interface as `slamm sim` does); the sheet's pixels, rendered
// without the robot and without depth noise, are the same before and after wherever no object
// covers them, and the renderer's decal stays where the scene put it.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

#include "host/sim/render_world.h"
#include "host/sim/scene_renderer.h"
#include "robot/hardware/sim_robot.h"
#include "robot/planning/joint_space_planner.h"
#include "robot/planning/manipulation_planner.h"
#include "robot/planning/plan_commands.h"
#include "robot/planning/planning_scene.h"
#include "robot/sim/scene_parser.h"
#include "tests/support/gpu_test.h"

namespace slamm {
namespace {

using Eigen::Vector3d;

sim::Scene noiseless_default_scene() {
  sim::Scene s = sim::default_scene();
  s.camera.noise.quantization.enabled = false;
  s.camera.noise.axial.enabled = false;
  s.camera.noise.grazing.enabled = false;
  s.camera.noise.edges.enabled = false;
  return s;
}

// Distance from an object's centre to the decal's rectangle on the table (0 inside it).
double distance_to_decal(const sim::Decal& d, const Vector3d& p_world) {
  const Vector3d p = d.T_world_decal.inverse() * p_world;
  const double dx = std::max(0.0, std::abs(p.x()) - d.size.x() / 2);
  const double dy = std::max(0.0, std::abs(p.y()) - d.size.y() / 2);
  return std::hypot(dx, dy);
}

// Pixels whose ray meets the table top inside the decal (mask decal_mask_id: nothing in front of it).
std::vector<std::size_t> decal_pixels(const SimFrame& f, const sim::Decal& d) {
  std::vector<std::size_t> out;
  const auto& k = f.intrinsics;
  const sim::Pose T_decal_camera = d.T_world_decal.inverse() * f.T_world_camera;
  for (int y = 0; y < k.height; ++y) {
    for (int x = 0; x < k.width; ++x) {
      const Vector3d ray = T_decal_camera.linear() *
                           Vector3d((x - double{k.cx}) / double{k.fx}, (y - double{k.cy}) / double{k.fy}, 1.0);
      const Vector3d o = T_decal_camera.translation();
      if (ray.z() >= 0) continue;
      const Vector3d hit = o - ray * (o.z() / ray.z());  // on the decal's plane (z = 0)
      // 2 mm inside its edges: the edge pixels are the decal's or the table's by rounding.
      if (std::abs(hit.x()) < d.size.x() / 2 - 0.002 && std::abs(hit.y()) < d.size.y() / 2 - 0.002)
        out.push_back(static_cast<std::size_t>(y) * static_cast<std::size_t>(k.width) +
                      static_cast<std::size_t>(x));
    }
  }
  return out;
}

class SimDecalGpu : public test::GpuTest {};

TEST_F(SimDecalGpu, ThePaperHasNoPhysicsBody) {
  const sim::Scene scene = sim::default_scene();
  const hardware::SimRobot robot(scene);
  const mjModel& m = robot.world().model();
  ASSERT_FALSE(scene.decals.empty());
  for (const sim::Decal& d : scene.decals) {
    EXPECT_EQ(mj_name2id(&m, mjOBJ_BODY, d.name.c_str()), -1) << d.name;
    EXPECT_EQ(mj_name2id(&m, mjOBJ_GEOM, d.name.c_str()), -1) << d.name;
    for (int g = 0; g < m.ngeom; ++g) {
      const char* name = mj_id2name(&m, mjOBJ_GEOM, g);
      if (name) {
        EXPECT_EQ(std::string(name).find(d.name), std::string::npos) << name;
      }
    }
  }
  // Physics knows the objects only: the decal is not among its movable things.
  EXPECT_EQ(robot.world().object_count(), scene.objects.size());
}

TEST_F(SimDecalGpu, PokingTheObjectNearestThePaperLeavesThePaperAsItWas) {
  const sim::Scene scene = noiseless_default_scene();
  const sim::Decal& paper = scene.decals.front();
  ASSERT_EQ(paper.name, "white_paper");
  std::size_t nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const double d = distance_to_decal(paper, scene.objects[i].T_world_object.translation());
    if (d < best) best = d, nearest = i;
  }
  const std::string target = scene.objects[nearest].name;

  hardware::SimRobot robot(scene);
  robot.advance(0.2);  // let the objects settle on the table
  SceneRenderer renderer(context(), scene, robot.model(), {.draw_robot = false});
  const auto render_now = [&] {
    SimState state;
    state.object_poses = robot.world().object_poses();
    state.robot = robot.world().robot_positions();
    state.robot.head_pan = 0;  // the same view before and after
    return renderer.render(state);
  };
  const SimFrame before = render_now();
  const sim::Pose decal_before = renderer.world().decals.front().T_world_decal;
  const Vector3d target_before = robot.world().object_pose(nearest).translation();

  planning::quiet_ompl_logging();
  planning::seed_ompl(20240607);
  planning::PlannerOptions options;
  options.joint.time_limit_s = 5.0;  // the dev preset's sanitizers slow collision checks
  const planning::ManipulationPlanner planner(robot.model(), options);
  sim::Scene now = scene;
  for (std::size_t i = 0; i < now.objects.size(); ++i)
    now.objects[i].T_world_object = robot.world().object_pose(i);
  planning::PlanRequest request;
  request.target = planning::estimate_from_object(now.objects[nearest]);
  request.current = robot.joint_state().position;
  request.allow_grasp = false;  // a poke, as the demo does
  const planning::PlanOutcome outcome = planner.plan(planning::planning_scene_from(now, target), request);
  ASSERT_TRUE(outcome.ok()) << target << ": " << outcome.failure().detail;
  for (const planning::PlanCommand& c : planning::plan_commands(outcome.plan())) {
    const hardware::CommandResult sent = c.kind == planning::PlanCommand::Kind::gripper
                                             ? robot.gripper(c.side, c.grip)
                                             : robot.send_trajectory(c.trajectory);
    ASSERT_TRUE(sent.ok()) << c.label << ": " << sent.detail;
    ASSERT_TRUE(robot.wait(c.trajectory.duration() + 5.0).ok()) << c.label;
  }
  robot.advance(1.0);
  const double moved = (robot.world().object_pose(nearest).translation() - target_before).norm();
  ASSERT_GE(moved, 0.02) << target << " (nearest the paper) must really have been poked";

  const SimFrame after = render_now();
  EXPECT_TRUE(renderer.world().decals.front().T_world_decal.isApprox(decal_before, 0))
      << "the renderer's decal moved";
  EXPECT_TRUE(decal_before.isApprox(paper.T_world_decal, 0));
  const std::vector<std::size_t> pixels = decal_pixels(before, paper);
  std::size_t compared = 0, changed = 0, white = 0;
  for (const std::size_t i : pixels) {
    if (before.mask.pixels[i] != decal_mask_id(0) || after.mask.pixels[i] != decal_mask_id(0))
      continue;  // an object covers it
    ++compared;
    changed += before.rgba.pixels[i] != after.rgba.pixels[i] ||
               before.depth_ideal.pixels[i] != after.depth_ideal.pixels[i];
    const std::uint32_t c = before.rgba.pixels[i];
    white += (c & 0xff) > 180 && ((c >> 8) & 0xff) > 180 && ((c >> 16) & 0xff) > 180;
  }
  std::printf("[ measure  ] poked %s (%.0f mm from the paper) by %.1f mm: %zu of the paper's %zu "
              "pixels visible in both frames, %zu changed\n",
              target.c_str(), best * 1000, moved * 1000, compared, pixels.size(), changed);
  EXPECT_GT(compared, 1000u) << "the paper must be in view";
  EXPECT_GT(white, compared * 9 / 10) << "these pixels must show the white paper";
  EXPECT_EQ(changed, 0u);
}

// The mask names the decal where it shows: decal_mask_id(d), neither the table's 0 nor an object's
// id; every pixel inside the sheet's rectangle is the sheet's or an object's standing on it.
TEST_F(SimDecalGpu, ThePaperHasItsOwnMaskId) {
  const sim::Scene scene = noiseless_default_scene();
  ASSERT_FALSE(scene.decals.empty());
  const hardware::SimRobot robot(scene);
  SceneRenderer renderer(context(), scene, robot.model(), {.draw_robot = false});
  const SimFrame f = renderer.render(initial_sim_state(scene));
  const std::vector<std::size_t> pixels = decal_pixels(f, scene.decals.front());
  ASSERT_GT(pixels.size(), 1000u) << "the paper must be in view";
  std::size_t paper = 0, covered = 0;
  for (const std::size_t i : pixels) {
    const std::uint32_t id = f.mask.pixels[i];
    if (id == decal_mask_id(0)) ++paper;
    else if (id >= 1 && id <= scene.objects.size()) ++covered;
  }
  EXPECT_EQ(decal_mask_id(0), 500u);
  EXPECT_EQ(paper + covered, pixels.size()) << "pixels inside the sheet with the table's or a robot id";
  EXPECT_GT(paper, pixels.size() / 2);
  // Outside every decal, the table top keeps 0.
  const auto table_pixels = std::count(f.mask.pixels.begin(), f.mask.pixels.end(), 0u);
  EXPECT_GT(table_pixels, 1000);
}

}  // namespace
}  // namespace slamm
