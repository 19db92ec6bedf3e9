// The simulated head camera's depth noise model on the GPU (shaders/sim/depth_noise.comp): the
// statistics of its axial noise, disparity quantisation, grazing and edge dropouts, measured on
// a flat wall. tests/host/test_sim_render_gpu.cpp checks the ideal images.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "host/sim/scene_renderer.h"
#include "tests/host/sim_render_test_helpers.h"
#include "tests/support/gpu_test.h"
#include "tests/support/random.h"

namespace slamm {
namespace {

using Eigen::Vector3d;
using sim::Pose;
using namespace test_sim;

// The rendering tests' fixture, less their comparison with the CPU reference.
class SimRenderGpu : public test::GpuTest {
 protected:
  std::mt19937 rng{test::fresh_seed()};
  robot::RobotModel baxter = robot::baxter_model();
};

// ---- The depth noise model ----------------------------------------------------------------

// A large flat wall (8 x 8 m box) facing a camera far from the table and the robot, turned by
// 8 degrees about two axes so that each image spans many quantisation steps.
struct WallRig {
  sim::Scene scene;
  Pose camera;
  Pose wall_at(double distance) const {
    Pose T = camera;
    T.translate(Vector3d(0, 0, distance));
    T.rotate(Eigen::AngleAxisd(8 * std::numbers::pi / 180, Vector3d(1, 1, 0).normalized()));
    T.translate(Vector3d(0, 0, 0.05));  // the box's front face at the distance
    return T;
  }
};

WallRig wall_rig(const sim::DepthNoise& noise) {
  WallRig rig;
  rig.scene = small_scene();
  rig.scene.camera.noise = noise;
  rig.scene.camera.max_depth = 100;
  sim::SceneObject wall;
  wall.name = "wall";
  wall.parts.push_back({{sim::ShapeKind::kBox, Vector3d(8, 8, 0.1)}, Pose::Identity(), {}});
  rig.scene.objects = {wall};
  rig.camera = look_at(Vector3d(10, 0, 5), Vector3d(11, 0, 5));
  return rig;
}

double axial_sigma(const sim::DepthNoise::AxialNoise& a, double z) {
  return a.sigma_min + a.sigma_z2 * (z - a.z_min) * (z - a.z_min);
}

struct Moments {
  double mean = 0, std = 0;
  std::size_t n = 0;
};
template <class Fn>
Moments moments(const SimFrame& f, Fn&& value_at) {
  double s = 0, s2 = 0;
  Moments m;
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    if (f.depth_ideal.pixels[i] <= 0 || f.depth.pixels[i] <= 0) continue;
    const double v = value_at(i);
    s += v;
    s2 += v * v;
    ++m.n;
  }
  m.mean = s / static_cast<double>(m.n);
  m.std = std::sqrt(std::max(0.0, s2 / static_cast<double>(m.n) - m.mean * m.mean));
  return m;
}

TEST_F(SimRenderGpu, AxialNoiseIsUnbiasedWithSigmaGrowingWithZSquared) {
  sim::DepthNoise noise = sim::default_scene().camera.noise;
  noise.quantization.enabled = noise.grazing.enabled = noise.edges.enabled = false;
  const WallRig rig = wall_rig(noise);
  SceneRenderer renderer(context(), rig.scene, baxter, {.draw_robot = false});
  const auto frame0 = static_cast<std::uint32_t>(rng());
  for (const double z : {0.8, 1.6, 2.4, 3.2}) {
    SimState state;
    state.object_poses = {rig.wall_at(z)};
    state.frame_index = frame0 + static_cast<std::uint32_t>(10 * z);
    const SimFrame f = renderer.render(state, rig.camera);
    const auto raw = moments(f, [&](std::size_t i) {
      return double{f.depth.pixels[i]} - double{f.depth_ideal.pixels[i]};
    });
    const auto normalised = moments(f, [&](std::size_t i) {
      return (double{f.depth.pixels[i]} - double{f.depth_ideal.pixels[i]}) /
             axial_sigma(noise.axial, double{f.depth_ideal.pixels[i]});
    });
    std::printf(
        "z %.1f m: mean error %+.3f mm, std %.3f mm (model sigma(z) %.3f mm), normalised std %.3f, "
        "%zu px\n",
        z, 1e3 * raw.mean, 1e3 * raw.std, 1e3 * axial_sigma(noise.axial, z), normalised.std, raw.n);
    ASSERT_EQ(raw.n, f.depth.size()) << "axial noise alone drops nothing";
    // 19200 samples: the mean of N(0, 1) is within 0.03 (4 standard errors), its std within 3 %.
    EXPECT_LT(std::abs(normalised.mean), 0.03) << "z " << z;
    EXPECT_NEAR(normalised.std, 1.0, 0.03) << "z " << z;
  }
}

TEST_F(SimRenderGpu, QuantisationSnapsToDisparityStepsAndKeepsTheNoiseUnbiased) {
  const sim::DepthNoise kinect = sim::default_scene().camera.noise;
  const double k = kinect.quantization.step_at_1m;
  // Quantisation alone: every reading on a disparity level, within half a step of the truth.
  {
    sim::DepthNoise noise;
    noise.quantization = kinect.quantization;
    const WallRig rig = wall_rig(noise);
    SceneRenderer renderer(context(), rig.scene, baxter, {.draw_robot = false});
    SimState state;
    state.object_poses = {rig.wall_at(2.0)};
    const SimFrame f = renderer.render(state, rig.camera);
    std::size_t off_level = 0, too_far = 0, levels = 0;
    std::set<long> seen;
    for (std::size_t i = 0; i < f.depth.size(); ++i) {
      const double z = f.depth.pixels[i], truth = f.depth_ideal.pixels[i];
      const double level = 1 / (k * z);
      off_level += std::abs(level - std::round(level)) > 1e-3;
      too_far += std::abs(z - truth) > 0.5 * k * z * z * 1.01 + 1e-6;
      seen.insert(std::lround(level));
    }
    levels = seen.size();
    EXPECT_EQ(off_level, 0u);
    EXPECT_EQ(too_far, 0u);
    EXPECT_GT(levels, 10u) << "the tilted wall spans many steps";
  }
  // Quantisation and axial noise: error mean near 0, variance sigma^2 + step^2 / 12 (the
  // wall's tilt spreads the true depth over many steps, so rounding acts as uniform dither).
  const WallRig rig = wall_rig([&] {
    sim::DepthNoise noise;
    noise.quantization = kinect.quantization;
    noise.axial = kinect.axial;
    return noise;
  }());
  SceneRenderer renderer(context(), rig.scene, baxter, {.draw_robot = false});
  const auto model = [&](double z) {
    const double s = axial_sigma(kinect.axial, z), step = k * z * z;
    return std::sqrt(s * s + step * step / 12);
  };
  std::vector<double> stds;
  for (const double z : {0.8, 1.6, 2.4, 3.2}) {
    SimState state;
    state.object_poses = {rig.wall_at(z)};
    state.frame_index = static_cast<std::uint32_t>(rng());
    const SimFrame f = renderer.render(state, rig.camera);
    const auto raw = moments(f, [&](std::size_t i) {
      return double{f.depth.pixels[i]} - double{f.depth_ideal.pixels[i]};
    });
    const auto normalised = moments(f, [&](std::size_t i) {
      return (double{f.depth.pixels[i]} - double{f.depth_ideal.pixels[i]}) /
             model(double{f.depth_ideal.pixels[i]});
    });
    std::printf(
        "z %.1f m: quantised+noisy mean %+.3f mm, std %.3f mm (model %.3f mm), normalised mean "
        "%+.3f std %.3f\n",
        z, 1e3 * raw.mean, 1e3 * raw.std, 1e3 * model(z), normalised.mean, normalised.std);
    EXPECT_LT(std::abs(normalised.mean), 0.05) << "z " << z;
    EXPECT_NEAR(normalised.std, 1.0, 0.05) << "z " << z;
    stds.push_back(raw.std);
  }
  // Growth with z^2: 0.8 m -> 3.2 m multiplies the model's spread by about 10.
  EXPECT_NEAR(stds.back() / stds.front(), model(3.2) / model(0.8), 0.1 * model(3.2) / model(0.8));
}

TEST_F(SimRenderGpu, GrazingSurfacesDropOutAsTheRampSays) {
  sim::DepthNoise noise;
  noise.grazing = sim::default_scene().camera.noise.grazing;
  sim::Scene scene = small_scene();
  scene.camera.noise = noise;
  scene.camera.max_depth = 1e4;
  scene.objects.clear();
  SceneRenderer renderer(context(), scene, baxter, {.draw_robot = false});
  // Looking along the floor, 15 degrees down, far from the table: angles from 50 to 90 degrees.
  const Pose camera =
      look_at(Vector3d(10, 0, 1), Vector3d(11, 0, 1 - std::tan(15 * std::numbers::pi / 180)));
  SimState state;
  state.frame_index = static_cast<std::uint32_t>(rng());
  const SimFrame f = renderer.render(state, camera);
  double expected = 0, variance = 0;
  std::size_t dropped = 0, early = 0, late = 0, floor_pixels = 0;
  const double start = noise.grazing.start_deg, end = noise.grazing.end_deg;
  for (std::size_t i = 0; i < f.depth.size(); ++i) {
    if (f.depth_ideal.pixels[i] <= 0) continue;  // above the horizon
    ++floor_pixels;
    const double angle =
        std::acos(std::clamp(double{f.cos_view.pixels[i]}, 0.0, 1.0)) * 180 / std::numbers::pi;
    const double p = std::clamp((angle - start) / (end - start), 0.0, 1.0);
    const bool drop = f.depth.pixels[i] == 0;
    expected += p;
    variance += p * (1 - p);
    dropped += drop;
    early += drop && angle < start - 0.01;
    late += !drop && angle > end + 0.01;
  }
  std::printf("floor pixels %zu: dropped %zu, expected %.1f +- %.1f\n", floor_pixels, dropped,
              expected, std::sqrt(variance));
  ASSERT_GT(floor_pixels, f.depth.size() / 2);
  EXPECT_GT(dropped, floor_pixels / 20) << "grazing pixels must drop out";
  EXPECT_EQ(early, 0u) << "pixels below the ramp's start dropped";
  EXPECT_EQ(late, 0u) << "pixels beyond the ramp's end kept";
  EXPECT_LT(std::abs(static_cast<double>(dropped) - expected), 4 * std::sqrt(variance) + 1);
}

TEST_F(SimRenderGpu, DepthEdgesDropOutWithTheirProbability) {
  sim::DepthNoise noise;
  noise.edges = sim::default_scene().camera.noise.edges;
  WallRig rig = wall_rig(noise);
  sim::SceneObject block;
  block.name = "block";
  block.parts.push_back({{sim::ShapeKind::kBox, Vector3d(0.4, 0.3, 0.2)}, Pose::Identity(), {}});
  rig.scene.objects.push_back(block);
  SceneRenderer renderer(context(), rig.scene, baxter, {.draw_robot = false});
  SimState state;
  Pose block_pose = rig.camera * Eigen::Translation3d(0.1, 0.05, 1.5) * random_rotation(rng);
  state.object_poses = {rig.wall_at(2.2), block_pose};
  state.frame_index = static_cast<std::uint32_t>(rng());
  const SimFrame f = renderer.render(state, rig.camera);
  const int w = f.intrinsics.width, h = f.intrinsics.height, r = noise.edges.width_px;
  std::size_t edge = 0, edge_dropped = 0, interior_dropped = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float z = f.depth_ideal.at(x, y);
      bool is_edge = false;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const float zn = f.depth_ideal.at(nx, ny);
          // The shader's own test in float; only pixels clearly on either side count.
          is_edge =
              is_edge || zn <= 0 || std::abs(zn - z) > static_cast<float>(noise.edges.depth_jump);
        }
      }
      const bool dropped = f.depth.at(x, y) == 0;
      edge += is_edge;
      edge_dropped += is_edge && dropped;
      interior_dropped += !is_edge && dropped;
    }
  }
  const double p = noise.edges.probability;
  std::printf("edge pixels %zu, dropped %zu (%.3f, model %.2f)\n", edge, edge_dropped,
              static_cast<double>(edge_dropped) / static_cast<double>(edge), p);
  ASSERT_GT(edge, 100u) << "the block's outline must be in view";
  EXPECT_EQ(interior_dropped, 0u);
  EXPECT_NEAR(static_cast<double>(edge_dropped) / static_cast<double>(edge), p,
              4 * std::sqrt(p * (1 - p) / static_cast<double>(edge)));
}

}  // namespace
}  // namespace slamm
