// The simulated head camera on the GPU (shaders/sim/render.comp, shaders/sim/depth_noise.comp,
// host/sim/scene_renderer.h): ideal depth, mask and colour against the CPU reference
// (host/sim/render_reference.h) for boxes, spheres, cylinders, capsules and the robot's links
// from random poses; the mask against the geometry it claims (every pixel's 3D point lies on the
// surface of the shapes its id names); determinism for a seed; and figures of the default
// scene. tests/host/test_sim_depth_noise_gpu.cpp checks the noise model's statistics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>

#include "host/io/preview_images.h"
#include "host/sim/head_camera.h"
#include "host/sim/render_bench.h"
#include "host/sim/render_reference.h"
#include "host/sim/scene_renderer.h"
#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/ik.h"
#include "robot/kinematics/sampling.h"
#include "robot/sim/shape_geometry.h"
#include "tests/host/sim_render_test_helpers.h"
#include "tests/support/figures.h"
#include "tests/support/gpu_test.h"
#include "tests/support/random.h"

namespace slamm {
namespace {

using Eigen::Vector3d;
using sim::Pose;
using namespace test_sim;

class SimRenderGpu : public test::GpuTest {
 protected:
  std::mt19937 rng{test::fresh_seed()};
  robot::RobotModel baxter = robot::baxter_model();

  struct Agreement {
    std::size_t pixels = 0, hits = 0, ties = 0, unexplained = 0, colour_bad = 0;
    double max_depth_error = 0;
  };

  // Compares `samples` random pixels of a frame with the CPU reference (double precision, and
  // slow under the sanitizers: all 19200 pixels of a frame took seconds). A pixel whose id or
  // depth differs is a tie when the reference, nudged by 0.02 px, agrees with the GPU: the ray
  // grazes a silhouette or an edge where float and double rounding pick different surfaces.
  Agreement compare_with_reference(const SimFrame& f, const RenderWorld& world,
                                   int samples = 4000) {
    Agreement a;
    const auto& k = f.intrinsics;
    // 1 mm within any depth sensor's range (10 m); beyond it - the floor near the horizon,
    // hundreds of metres out on some random poses - float ray-plane intersection is good to
    // about 1e-5 of the distance (2 mm at 290 m with SLAMM_TEST_SEED=2183079469), and worse the
    // more grazing the ray (0.7 m at 5951 m with SLAMM_TEST_SEED=4151800568). No sensor reads
    // that far, so there only the hit and the id must agree.
    constexpr double kDepthTolerance = 1e-3, kRelativeTolerance = 1e-5, kSensorRange = 10.0;
    std::uniform_int_distribution<int> px(0, k.width - 1), py(0, k.height - 1);
    for (int sample = 0; sample < samples; ++sample) {
      const int x = px(rng), y = py(rng);
      ++a.pixels;
      const auto ref = reference::render_pixel(world, k, f.T_world_camera, x, y);
      const double gpu_depth = f.depth_ideal.at(x, y);
      const std::uint32_t gpu_id = mask_at(f, x, y);
      const auto agrees = [&](const reference::SimPixel& r) {
        const bool beyond_any_sensor = r.depth > kSensorRange && gpu_depth > kSensorRange;
        return r.hit == (gpu_depth > 0) && r.id == gpu_id &&
               (beyond_any_sensor ||
                std::abs(r.depth - gpu_depth) < std::max(kDepthTolerance, kRelativeTolerance * r.depth));
      };
      if (agrees(ref)) {
        if (ref.hit) {
          ++a.hits;
          if (ref.depth < kSensorRange) {
            a.max_depth_error = std::max(a.max_depth_error, std::abs(ref.depth - gpu_depth));
          }
          const std::uint32_t rgba = f.rgba.at(x, y);
          for (int c = 0; c < 3; ++c) {
            const double gpu_c = static_cast<double>((rgba >> (8 * c)) & 0xffu);
            if (std::abs(gpu_c - std::round(ref.srgb[c] * 255.0)) > 2.0) {
              ++a.colour_bad;
              break;
            }
          }
        }
        continue;
      }
      bool tie = false;
      for (int j = 0; j < 8 && !tie; ++j) {
        const double angle = j * std::numbers::pi / 4;
        tie = agrees(reference::render_pixel(world, k, f.T_world_camera, x + 0.02 * std::cos(angle),
                                             y + 0.02 * std::sin(angle)));
      }
      if (tie) {
        ++a.ties;
      } else if (a.unexplained++ < 5) {
        std::printf("pixel (%d, %d): gpu id %u depth %.6f, reference id %u depth %.6f\n", x, y,
                    gpu_id, gpu_depth, ref.id, ref.depth);
      }
    }
    return a;
  }

  void expect_agreement(const Agreement& a, const char* what) {
    EXPECT_EQ(a.unexplained, 0u) << what;
    EXPECT_LE(a.ties, a.pixels / 100) << what << ": silhouette ties";
    EXPECT_LT(a.max_depth_error, 1e-3) << what;
    EXPECT_LE(a.colour_bad, a.pixels / 100)
        << what << ": pixels whose colour differs by more than 2/255";
  }
};

// ---- Geometry against the CPU reference --------------------------------------------------

sim::Shape random_shape(sim::ShapeKind kind, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  sim::Shape s;
  s.kind = kind;
  s.extents = Vector3d(0.05 + 0.25 * u(rng), 0.05 + 0.25 * u(rng), 0.05 + 0.25 * u(rng));
  s.radius = 0.04 + 0.09 * u(rng);
  s.length =
      kind == sim::ShapeKind::kCapsule ? 2 * s.radius + 0.02 + 0.25 * u(rng) : 0.05 + 0.25 * u(rng);
  return s;
}

TEST_F(SimRenderGpu, AnalyticShapesMatchTheReferenceFromRandomPoses) {
  std::uniform_real_distribution<double> u(0, 1);
  for (const auto kind : {sim::ShapeKind::kBox, sim::ShapeKind::kSphere, sim::ShapeKind::kCylinder,
                          sim::ShapeKind::kCapsule}) {
    sim::Scene scene = small_scene();
    scene.camera.noise = no_noise();
    sim::SceneObject object;
    object.name = "probe_shape";
    object.parts.push_back({random_shape(kind, rng), Pose::Identity(), {}});
    object.parts[0].appearance.color = sim::Rgb(0.8f, 0.3f, 0.1f);
    if (u(rng) < 0.5) {  // half of the shapes wear a checker, to test patterns in object frames
      object.parts[0].appearance.texture =
          sim::ProceduralTexture{sim::ProceduralTexture::Kind::kChecker,
                                 {sim::Rgb(0.9f, 0.9f, 0.9f), sim::Rgb(0.1f, 0.2f, 0.6f)},
                                 0.03,
                                 360 * u(rng)};
    }
    scene.objects = {object};
    SceneRenderer renderer(context(), scene, baxter, {.draw_robot = false});
    for (int trial = 0; trial < 3; ++trial) {
      SimState state;
      Pose T_world_object = random_rotation(rng);
      const Vector3d centre(0.7 + 0.4 * u(rng), -0.3 + 0.6 * u(rng), 0.9 + 0.3 * u(rng));
      T_world_object.translation() = centre;
      state.object_poses = {T_world_object};
      // From above, 0.4-1 m away, aimed near the shape's centre.
      Vector3d dir(u(rng) - 0.5, u(rng) - 0.5, 0.2 + u(rng));
      const Vector3d eye = centre + (0.4 + 0.6 * u(rng)) * dir.normalized();
      const Vector3d aim = centre + 0.03 * Vector3d(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
      const SimFrame f = renderer.render(state, look_at(eye, aim));
      const auto a = compare_with_reference(f, renderer.world());
      const auto object_pixels = std::count(f.mask.pixels.begin(), f.mask.pixels.end(), 1u);
      std::printf(
          "shape %d trial %d: %zu object px, %zu sampled hits, max |depth - reference| %.3g m, %zu "
          "ties, "
          "%zu colour misses\n",
          static_cast<int>(kind), trial, static_cast<std::size_t>(object_pixels), a.hits,
          a.max_depth_error, a.ties, a.colour_bad);
      EXPECT_GT(object_pixels, 40) << "the shape must be in view";
      expect_agreement(a, "analytic shape");
    }
  }
}

TEST_F(SimRenderGpu, DefaultSceneWithRandomArmsMatchesTheReference) {
  sim::Scene scene = small_scene();
  scene.camera.noise = no_noise();
  SceneRenderer renderer(context(), scene, baxter);
  std::uniform_real_distribution<double> pan(-0.4, 0.4);
  std::size_t robot_pixels = 0;
  for (int trial = 0; trial < 3; ++trial) {
    SimState state = initial_sim_state(scene);
    state.robot.left = robot::random_configuration(baxter.arm(robot::Side::left), rng);
    state.robot.right = robot::random_configuration(baxter.arm(robot::Side::right), rng);
    state.robot.head_pan = pan(rng);
    const SimFrame f = renderer.render(state);
    robot_pixels += static_cast<std::size_t>(std::count_if(
        f.mask.pixels.begin(), f.mask.pixels.end(), [](std::uint32_t id) { return id >= 1000; }));
    const auto a = compare_with_reference(f, renderer.world());
    std::printf(
        "trial %d: max |depth - reference| %.3g m over %zu hits, %zu ties, %zu colour misses\n",
        trial, a.max_depth_error, a.hits, a.ties, a.colour_bad);
    expect_agreement(a, "default scene");
  }
  std::printf("robot pixels over the trials: %zu\n", robot_pixels);
}

// ---- The mask names the geometry the depth lands on ---------------------------------------

TEST_F(SimRenderGpu, MaskIdsNameTheSurfaceEveryPixelLandsOn) {
  sim::Scene scene = small_scene();
  scene.camera.noise = no_noise();
  SceneRenderer renderer(context(), scene, baxter);
  SimState state = initial_sim_state(scene);
  // The left gripper pointing down 20 cm above the middle of the table (IK), so the arm's links
  // cross the view and robot pixels are checked too. The objects are nudged at random.
  Pose target = Pose::Identity();
  target.linear() = Eigen::AngleAxisd(std::numbers::pi, Vector3d::UnitX()).toRotationMatrix();
  target.translation() = scene.T_world_torso.inverse() * Vector3d(0.75, 0.15, 1.0);
  const auto ik = robot::solve_ik(baxter.arm(robot::Side::left), target, state.robot.left);
  ASSERT_TRUE(ik.solved());
  state.robot.left = ik.q;
  std::uniform_real_distribution<double> nudge(-0.01, 0.01);
  for (auto& pose : state.object_poses) pose.translation() += Vector3d(nudge(rng), nudge(rng), 0);
  const SimFrame f = renderer.render(state);
  test::write_figure("sim_arm_rgb.png", rgb_preview(f.rgba));
  test::write_figure("sim_arm_mask.png", mask_preview(f.mask));
  const auto links = robot::link_poses(baxter, state.robot);
  const auto table = sim::table_boxes(scene.table);
  std::vector<std::size_t> per_id(scene.objects.size() + 1, 0);
  std::size_t robot_pixels = 0, decal_pixels = 0, off_surface = 0;
  double worst = 0;
  for (int y = 0; y < f.intrinsics.height; ++y) {
    for (int x = 0; x < f.intrinsics.width; ++x) {
      const double z = f.depth_ideal.at(x, y);
      ASSERT_GT(z, 0) << "the floor is everywhere below the camera";
      const Vector3d p = pixel_point(f, x, y, z);
      const std::uint32_t id = mask_at(f, x, y);
      double d = 1e9;
      if (id == 0) {
        d = std::abs(p.z());  // the floor
        for (const auto& b : table)
          d = std::min(d, std::abs(sdf_box(b.T_world_box.inverse() * p, b.extents / 2)));
      } else if (id <= scene.objects.size()) {
        const auto& o = scene.objects[id - 1];
        for (const auto& part : o.parts) {
          d = std::min(d,
                       sdf_shape(part.shape,
                                 (state.object_poses[id - 1] * part.T_object_part).inverse() * p));
        }
        d = std::abs(d);
        ++per_id[id];
      } else if (id >= decal_mask_id(0) && id < decal_mask_id(scene.decals.size())) {
        // A decal: on the table top's plane, inside the decal's rectangle.
        const auto& decal = scene.decals[id - decal_mask_id(0)];
        const Vector3d q = decal.T_world_decal.inverse() * p;
        d = std::abs(q.z()) + std::max(0.0, std::abs(q.x()) - decal.size.x() / 2) +
            std::max(0.0, std::abs(q.y()) - decal.size.y() / 2);
        ++decal_pixels;
      } else {
        ASSERT_GE(id, 1000u) << "unknown id at (" << x << ", " << y << ")";
        const std::size_t link = id - 1000;
        ASSERT_LT(link, links.size());
        const Vector3d q = (scene.T_world_torso * links[link]).inverse() * p;
        for (const auto& shape : baxter.description().links[link].collision)
          d = std::min(d, sdf_link_shape(shape, q));
        d = std::abs(d);
        ++robot_pixels;
      }
      worst = std::max(worst, d);
      off_surface += d > 1e-3;
    }
  }
  std::printf("robot pixels %zu, worst distance of a pixel's point from its id's surface %.3g m\n",
              robot_pixels, worst);
  EXPECT_EQ(off_surface, 0u)
      << "pixels whose point is more than 1 mm from the surface of the shapes their id names";
  for (std::size_t i = 1; i < per_id.size(); ++i) {
    EXPECT_GT(per_id[i], 10u) << scene.objects[i - 1].name << " must be visible in the head camera";
  }
  EXPECT_GT(robot_pixels, 1000u) << "the reaching arm must be in view";
  EXPECT_GT(decal_pixels, 100u) << "the paper decal must be in view with its own id";
}

// ---- Determinism and the data sets' depth format ------------------------------------------

TEST_F(SimRenderGpu, NoiseIsAFunctionOfSeedAndFrameIndex) {
  const sim::Scene scene = small_scene();  // every noise effect on, as the default scene says
  SimState state = initial_sim_state(scene);
  state.frame_index = static_cast<std::uint32_t>(rng());
  const SimFrame a = SceneRenderer(context(), scene, baxter).render(state);
  const SimFrame b = SceneRenderer(context(), scene, baxter).render(state);
  EXPECT_EQ(
      0, std::memcmp(a.depth.pixels.data(), b.depth.pixels.data(), a.depth.size() * sizeof(float)));
  EXPECT_EQ(a.depth_mm.pixels, b.depth_mm.pixels);
  EXPECT_EQ(a.rgba.pixels, b.rgba.pixels);
  EXPECT_EQ(a.mask.pixels, b.mask.pixels);

  const auto differing = [&](const SimFrame& other) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.depth.size(); ++i)
      n += a.depth.pixels[i] != other.depth.pixels[i];
    return n;
  };
  SimState next = state;
  ++next.frame_index;
  const SimFrame c = SceneRenderer(context(), scene, baxter).render(next);
  sim::Scene reseeded = scene;
  reseeded.seed ^= 0x5eedull << 32;  // only the high half: both halves must matter
  const SimFrame d = SceneRenderer(context(), reseeded, baxter).render(state);
  std::printf("pixels differing: next frame %zu, other seed %zu of %zu\n", differing(c),
              differing(d), a.depth.size());
  EXPECT_GT(differing(c), a.depth.size() / 2);
  EXPECT_GT(differing(d), a.depth.size() / 2);
  EXPECT_EQ(a.mask.pixels, c.mask.pixels) << "noise never touches the mask";

  // The millimetre image is the metric one rounded, and the sensor's range holds.
  std::size_t bad = 0;
  for (std::size_t i = 0; i < a.depth.size(); ++i) {
    const double z = a.depth.pixels[i];
    bad += a.depth_mm.pixels[i] != static_cast<std::uint16_t>(std::lround(z * 1000));
    bad += z != 0 && (z < scene.camera.min_depth || z > scene.camera.max_depth);
  }
  EXPECT_EQ(bad, 0u);
}

TEST_F(SimRenderGpu, HeadPanTurnsTheCameraAboutThePanAxis) {
  const sim::Scene scene = sim::default_scene();
  const Pose zero = head_camera_pose(scene, baxter.head(), 0.0);
  // The renderer's camera is the robot description's RGB-D sensor (one source of truth, that
  // the planner uses too), not a pose of the scene's.
  EXPECT_LT((zero.matrix() - (scene.T_world_torso * robot::head_rgbd_pose(baxter.head(), 0.0)).matrix()).norm(),
            1e-12);
  const double pan = 0.35;
  const Pose turned = head_camera_pose(scene, baxter.head(), pan);
  // The pan axis is vertical through the head joint: height kept, heading turned by `pan`.
  EXPECT_NEAR(turned.translation().z(), zero.translation().z(), 1e-12);
  const Vector3d f0 = zero.linear().col(2), f1 = turned.linear().col(2);
  EXPECT_NEAR(std::atan2(f1.y(), f1.x()) - std::atan2(f0.y(), f0.x()), pan, 1e-9);
  EXPECT_NEAR(f1.z(), f0.z(), 1e-12);
}

TEST_F(SimRenderGpu, RejectsAStateWithTheWrongNumberOfObjects) {
  SceneRenderer renderer(context(), small_scene(), baxter);
  SimState state = initial_sim_state(renderer.scene());
  state.object_poses.pop_back();
  EXPECT_THROW(renderer.prepare(state), std::invalid_argument);
}

// ---- Figures of the default scene, and its time per frame ---------------------------------

TEST_F(SimRenderGpu, DefaultSceneAtFullSizeFiguresAndTime) {
  const sim::Scene scene = sim::default_scene();
  SceneRenderer renderer(context(), scene, baxter);
  const SimState state = initial_sim_state(scene);
  const SimFrame f = renderer.render(state);
  test::write_figure("sim_rgb.png", rgb_preview(f.rgba));
  test::write_figure("sim_depth.png", io::depth_preview(f.depth, 0.5f, 2.5f));
  test::write_figure("sim_depth_ideal.png", io::depth_preview(f.depth_ideal, 0.5f, 2.5f));
  test::write_figure("sim_mask.png", mask_preview(f.mask));
  // Every object in view and resting on the table: its pixels' points lie above the table top.
  const double top = scene.table.T_world_table.translation().z();
  std::vector<std::size_t> pixels(scene.objects.size() + 1, 0);
  std::size_t below = 0, valid = 0;
  for (int y = 0; y < f.intrinsics.height; ++y) {
    for (int x = 0; x < f.intrinsics.width; ++x) {
      const std::uint32_t id = f.mask.at(x, y);
      valid += f.depth.at(x, y) > 0;
      if (id == 0 || id > scene.objects.size()) continue;
      ++pixels[id];
      below += pixel_point(f, x, y, f.depth_ideal.at(x, y)).z() < top - 1e-3;
    }
  }
  for (std::size_t i = 1; i < pixels.size(); ++i) {
    std::printf("%-16s %6zu px\n", scene.objects[i - 1].name.c_str(), pixels[i]);
    EXPECT_GT(pixels[i], 200u) << scene.objects[i - 1].name;
  }
  EXPECT_EQ(below, 0u);
  EXPECT_GT(valid, f.depth.size() * 9 / 10) << "noise drops a few pixels, not most";

  const auto t = bench_sim_render(context(), scene, baxter, 5);
  std::printf(
      "sim render %dx%d: render %.2f ms, noise %.2f ms (GPU), %.2f ms per frame (host wall)\n",
      t.width, t.height, t.render_ms, t.noise_ms, t.frame_ms);
  EXPECT_GT(t.render_ms, 0.0);
}

}  // namespace
}  // namespace slamm
