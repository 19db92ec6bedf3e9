// Upsilon, ray casting, on the GPU: against the analytic depth of a plane and spheres, against
// reference::raycast on the same volume from random poses, and fusion followed by ray casting
// from the same pose reproducing the fused depth (at 128^3 and at 512^3, the texel views' limit).
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <optional>
#include <random>

#include "engine/stream.h"
#include "engine/transfer.h"
#include "host/core/gpu_image.h"
#include "host/core/pixel_window.h"
#include "host/slam/preprocess_reference.h"
#include "host/slam/raycaster.h"
#include "host/slam/reference_pyramid.h"
#include "host/slam/synthetic_frame.h"
#include "host/slam/tsdf_integrator.h"
#include "host/slam/tsdf_reference.h"
#include "host/slam/tsdf_volume.h"
#include "host/io/preview_images.h"
#include "tests/support/figures.h"
#include "tests/support/analytic_scene.h"
#include "tests/support/gpu_test.h"
#include "tests/support/random.h"

namespace slamm {
namespace {

using test::Scene;
using test::analytic_grid;
using test::random_scene;

constexpr int kW = 160, kH = 120;
const Intrinsics kK{140.0f, 140.0f, 79.5f, 59.5f, kW, kH};

// A 1.6 m volume that holds the floor and spheres in front of the camera (at the origin).
const Pose kVolumePose(Eigen::Translation3d(-0.8, -0.9, 0.3));

// Whether the ray of pixel (x, y) enters the volume (or starts, at the near plane) where the
// voxel it enters holds an observed tsdf under 1: inside a surface's truncation band.
bool enters_in_a_band(const TsdfGrid& grid, const Intrinsics& k, const Pose& world_from_camera, int x, int y) {
  const Pose volume_from_camera = grid.world_from_volume.inverse() * world_from_camera;
  const Eigen::Vector3d origin = volume_from_camera.translation() / grid.voxel_size;
  const Eigen::Vector3d dir =
      volume_from_camera.linear() * Eigen::Vector3d((x - double{k.cx}) / double{k.fx}, (y - double{k.cy}) / double{k.fy}, 1.0) /
      grid.voxel_size;
  double t_in = 0.1, t_out = 1e9;  // the ray caster's near plane, in camera z
  for (int a = 0; a < 3; ++a) {
    const double t0 = (0.0 - origin[a]) / dir[a], t1 = (grid.n - origin[a]) / dir[a];
    t_in = std::max(t_in, std::min(t0, t1));
    t_out = std::min(t_out, std::max(t0, t1));
  }
  if (t_in >= t_out) return false;
  const Eigen::Vector3d entry = origin + t_in * dir;
  const auto cell = [&](int a) { return std::clamp(static_cast<int>(std::floor(entry[a])), 0, grid.n - 1); };
  const std::size_t v = grid.index(cell(0), cell(1), cell(2));
  return grid.weight[v] > 0 && grid.tsdf[v] < 1.0f;
}

class RaycastGpu : public test::GpuTest {
 protected:
  std::mt19937 rng{test::fresh_seed()};
  Raycaster raycaster{context()};

  void expect_cast_reproduces_fused_depth(int resolution);

  RaycastImages cast(const TsdfVolume& volume, const Intrinsics& k, const Pose& pose) {
    RaycastMaps maps(context(), k);
    engine::Stream s(context());
    s.begin();
    for (const auto* b : {&maps.depth, &maps.vertex, &maps.normal, &maps.rgba, &maps.intensity, &maps.gray}) {
      s.fill(*b, test::kPoison);
    }
    s.barrier();
    raycaster.record(s, volume, maps, pose);
    s.submit_and_wait();
    auto images = read_back(context(), maps);
    EXPECT_EQ(test::count_poison_in(images.depth.pixels) + test::count_poison_in(images.vertex.pixels) +
                  test::count_poison_in(images.normal.pixels) + test::count_poison_in(images.gray.pixels),
              0u);
    return images;
  }
  // A random scene's analytic TSDF (96^3 over 1.6 m) uploaded into a device volume.
  TsdfGrid random_volume(std::optional<TsdfVolume>& volume) {
    const TsdfGrid grid = analytic_grid(random_scene(rng), 96, 1.6, kVolumePose);
    volume.emplace(context(), TsdfVolumeConfig{96, 1.6, kVolumePose, 4.0, 100.0f});
    volume->upload(context(), grid);
    return grid;
  }
  // A camera near the origin: about 5 cm and 3 degrees off in each axis.
  Pose random_camera() {
    std::normal_distribution<double> g(0.0, 1.0);
    Vector6d twist;
    for (int i = 0; i < 6; ++i) twist[i] = 0.05 * g(rng);
    return exp_se3(twist);
  }
};

TEST_F(RaycastGpu, DepthMatchesTheAnalyticSceneWithinAVoxel) {
  const Scene scene = random_scene(rng);
  const TsdfGrid grid = analytic_grid(scene, 128, 1.6, kVolumePose);
  TsdfVolume volume(context(), {128, 1.6, kVolumePose, 4.0, 100.0f});
  volume.upload(context(), grid);
  const auto out = cast(volume, kK, Pose::Identity());
  const auto analytic = [&](int x, int y) {
    return scene.depth(Eigen::Vector3d((x - double{kK.cx}) / double{kK.fx}, (y - double{kK.cy}) / double{kK.fy}, 1.0));
  };
  std::size_t expected = 0, wrong = 0;
  for (int y = 1; y + 1 < kH; ++y) {
    for (int x = 1; x + 1 < kW; ++x) {
      const Eigen::Vector3d ray((x - double{kK.cx}) / double{kK.fx}, (y - double{kK.cy}) / double{kK.fy}, 1.0);
      const auto truth = scene.depth(ray);
      // Silhouettes: where a neighbouring ray hits something more than 4 voxels away, the
      // pixel grazes a sphere's rim, and a voxel grid cannot promise one voxel there.
      bool silhouette = false;
      for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
        const auto n = analytic(x + dx, y + dy);
        silhouette = silhouette || !truth || !n || std::abs(*n - *truth) > 4 * grid.voxel_size;
      }
      if (silhouette) continue;
      const Eigen::Vector3d hit_point = truth ? Eigen::Vector3d(ray * *truth) : Eigen::Vector3d::Zero();
      // Only where the analytic hit lies well inside the volume.
      const Eigen::Vector3d in_volume = kVolumePose.inverse() * hit_point;
      if (!truth || (in_volume.array() < 0.05).any() || (in_volume.array() > 1.55).any()) continue;
      ++expected;
      const double d = out.depth.at(x, y);
      if (d <= 0 || std::abs(d - *truth) > grid.voxel_size) ++wrong;
    }
  }
  ASSERT_GT(expected, static_cast<std::size_t>(kW * kH / 5));
  EXPECT_LE(wrong, expected / 200) << wrong << " of " << expected << " pixels miss or are off by more than a voxel";
}

TEST_F(RaycastGpu, MatchesReferenceFromRandomPoses) {
  std::optional<TsdfVolume> volume;
  const TsdfGrid grid = random_volume(volume);
  for (int trial = 0; trial < 3; ++trial) {
    const Pose pose = random_camera();
    const auto gpu = cast(*volume, kK, pose);
    const auto cpu = reference::raycast(grid, kK, pose);
    const auto depth_tolerance = static_cast<float>(0.05 * grid.voxel_size);
    std::size_t bad = 0, hits = 0;
    for (std::size_t i = 0; i < cpu.depth.size(); ++i) {
      hits += cpu.depth.pixels[i] > 0;
      // A ray that enters the volume inside a surface's band: whether its first sample lies a
      // rounding hair outside the entry face (and leaps over a surface just inside it, the
      // known limit in raycast.comp) hangs on the last bit of the entry point, which GPU and
      // CPU round differently (seed 2587155952: a floor 1-3 voxels past the face, 145 rays).
      if (enters_in_a_band(grid, kK, pose, static_cast<int>(i % kW), static_cast<int>(i / kW))) continue;
      const bool both = cpu.depth.pixels[i] > 0 && gpu.depth.pixels[i] > 0;
      const bool neither = cpu.depth.pixels[i] == 0 && gpu.depth.pixels[i] == 0;
      // The march's step decisions can differ in the last float bit (the GPU fuses multiply-adds),
      // moving the crossing's interpolation by a fraction of a voxel: allow 5 % of a voxel.
      const bool close = both && std::abs(cpu.depth.pixels[i] - gpu.depth.pixels[i]) < depth_tolerance &&
                         glm::distance(cpu.normal.pixels[i], gpu.normal.pixels[i]) < 5e-3f &&
                         std::abs(cpu.gray.pixels[i] - gpu.gray.pixels[i]) < 5e-3f;
      if (!(neither || close) && bad == 0) {
        std::printf("first difference at %zu: cpu depth %g gpu depth %g, normals (%g %g %g) (%g %g %g), gray %g %g\n", i,
                    double{cpu.depth.pixels[i]}, double{gpu.depth.pixels[i]}, double{cpu.normal.pixels[i].x},
                    double{cpu.normal.pixels[i].y}, double{cpu.normal.pixels[i].z}, double{gpu.normal.pixels[i].x},
                    double{gpu.normal.pixels[i].y}, double{gpu.normal.pixels[i].z}, double{cpu.gray.pixels[i]},
                    double{gpu.gray.pixels[i]});
      }
      bad += !(neither || close);
    }
    // Not a vacuous comparison. A camera pitched up by 2-3 sigma sees little of the floor (seeds
    // gave 1870 and 2397 hits of 19200), so the bar is a twentieth of the image.
    EXPECT_GT(hits, cpu.depth.size() / 20);
    // A ray grazing a silhouette may take one more or one fewer voxel step on one side.
    EXPECT_LE(bad, cpu.depth.size() / 200) << bad << " pixels differ (trial " << trial << ")";
  }
}

TEST_F(RaycastGpu, EveryHitOfTheReferenceLiesInItsTilesRayRange) {
  // ray_ranges.comp: a ray starts at its tile's near and stops at its far, so every surface the
  // reference's full march finds must lie inside that range; the ranges must also be tighter
  // than the volume (a tile with no surface brick, or one that starts its rays deeper in).
  std::optional<TsdfVolume> volume;
  const TsdfGrid grid = random_volume(volume);
  const Pose pose = random_camera();
  RaycastMaps maps(context(), kK);
  engine::Stream s(context());
  s.begin();
  raycaster.record(s, *volume, maps, pose);
  s.submit_and_wait();
  const int tiles_x = (kW + SLAMM_RAY_TILE - 1) / SLAMM_RAY_TILE, tiles_y = (kH + SLAMM_RAY_TILE - 1) / SLAMM_RAY_TILE;
  const auto tiles = static_cast<std::size_t>(tiles_x * tiles_y);
  const auto bits = engine::download<std::uint32_t>(context(), maps.ray_ranges, 2 * tiles);
  const auto as_float = [](std::uint32_t b) { return std::bit_cast<float>(b); };
  const auto cpu = reference::raycast(grid, kK, pose);
  const auto slack = static_cast<float>(0.5 * grid.voxel_size);
  std::size_t hits = 0, outside = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const float d = cpu.depth.at(x, y);
      if (d <= 0.0f) continue;
      ++hits;
      const auto t = static_cast<std::size_t>((y / SLAMM_RAY_TILE) * tiles_x + x / SLAMM_RAY_TILE);
      outside += d < as_float(bits[t]) - slack || d > as_float(bits[tiles + t]) + slack;
    }
  }
  // Not vacuous; a camera pitched up sees little of the floor (seed 27214797: 3191 hits).
  ASSERT_GT(hits, static_cast<std::size_t>(kW * kH / 20));
  EXPECT_EQ(outside, 0u) << "of " << hits << " hits";
  std::size_t narrower = 0;
  for (std::size_t t = 0; t < tiles; ++t) {
    narrower += !(as_float(bits[tiles + t]) - as_float(bits[t]) >= static_cast<float>(grid.side()));
  }
  EXPECT_GT(narrower, tiles / 2) << "the ranges should be tighter than the volume's side";
}

// E's reference cast at `cast_level`: that level is the ray cast itself, the finer ones have no
// maps, and each coarser one must be what the CPU preprocess reference makes of the one above
// (block pyramid, vertex and normal maps).
void expect_pyramid_derived_from_cast(engine::Context& context, const Raycaster& raycaster, const TsdfVolume& volume,
                                      const Pose& camera, int cast_level) {
  const PreprocessParams params;
  ReferencePyramid pyramid(context, kK, params);
  engine::Stream s(context);
  s.begin();
  pyramid.record(s, raycaster, volume, camera, {}, cast_level);
  // The same cast made on its own, into maps of the cast level's size.
  const RaycastMaps direct(context, kK.level(cast_level));
  raycaster.record(s, volume, direct, camera);
  s.submit_and_wait();
  EXPECT_EQ(pyramid.cast_level(), cast_level);
  const TrackingPyramid levels = pyramid.tracking();
  const auto cast = read_back(context, direct);
  const auto c = static_cast<std::size_t>(cast_level);
  for (std::size_t l = 0; l < c; ++l) EXPECT_EQ(levels[l].vertex, nullptr) << "level " << l;
  {
    const Intrinsics& k = levels[c].intrinsics;
    ASSERT_EQ(k.width, kK.level(cast_level).width);
    const auto vertex = download_image<glm::vec4>(context, *levels[c].vertex, k.width, k.height);
    EXPECT_EQ(vertex.pixels, cast.vertex.pixels) << "the cast level is the ray cast";
  }
  reference::Level fine{cast.depth, cast.intensity};
  for (std::size_t l = c + 1; l < levels.size(); ++l) {
    const Intrinsics& k = levels[l].intrinsics;
    ASSERT_EQ(k.width, kK.level(static_cast<int>(l)).width);
    const reference::Level coarse = reference::pyramid_down(fine, params);
    const auto vertex = reference::vertex_map(coarse.depth, k);
    const auto normal = reference::normal_map(vertex, params);
    const auto gpu_vertex = download_image<glm::vec4>(context, *levels[l].vertex, k.width, k.height);
    const auto gpu_normal = download_image<glm::vec4>(context, *levels[l].normal, k.width, k.height);
    const auto gpu_intensity = download_image<float>(context, *levels[l].intensity, k.width, k.height);
    std::size_t valid = 0, bad = 0;
    for (std::size_t i = 0; i < vertex.size(); ++i) {
      valid += vertex.pixels[i].w > 0;
      bad += glm::distance(vertex.pixels[i], gpu_vertex.pixels[i]) > 1e-5f ||
             glm::distance(normal.pixels[i], gpu_normal.pixels[i]) > 1e-4f ||
             std::abs(coarse.intensity.pixels[i] - gpu_intensity.pixels[i]) > 1e-5f;
    }
    EXPECT_GT(valid, vertex.size() / 20) << "level " << l;  // not vacuous, also for a camera pitched up
    EXPECT_EQ(bad, 0u) << "level " << l;
    fine = coarse;
  }
}

TEST_F(RaycastGpu, ReferencePyramidDerivesTheCoarseLevelsFromTheCast) {
  std::optional<TsdfVolume> volume;
  random_volume(volume);
  expect_pyramid_derived_from_cast(context(), raycaster, *volume, random_camera(), 0);
}

TEST_F(RaycastGpu, ReferencePyramidCastAtLevelOneLeavesLevelZeroOut) {
  // The scene's E skips level 0 (SceneSlamConfig): the cast is made at level 1.
  std::optional<TsdfVolume> volume;
  random_volume(volume);
  expect_pyramid_derived_from_cast(context(), raycaster, *volume, random_camera(), 1);
}

TEST_F(RaycastGpu, AWindowOfTheViewCastsThoseRaysOfTheWholeView) {
  // An object's window (ObjectModel): the same rays as the whole view's, so the same maps, and
  // the coarse levels the same blocks of them.
  std::optional<TsdfVolume> volume;
  random_volume(volume);
  const PreprocessParams params;
  ReferencePyramid whole(context(), kK, params);
  ReferencePyramid windowed(context(), kK, params);
  const Pose pose = random_camera();
  engine::Stream s(context());
  s.begin();
  whole.record(s, raycaster, *volume, pose);
  s.submit_and_wait();
  const auto all = read_back(context(), whole.level0());
  // The window (corner a multiple of 8) where the whole view sees most of the random scene.
  PixelWindow w{0, 0, 72, 56};
  std::size_t most = 0;
  for (int y0 = 0; y0 + w.height <= kH; y0 += 8) {
    for (int x0 = 0; x0 + w.width <= kW; x0 += 8) {
      std::size_t n = 0;
      for (int y = 0; y < w.height; ++y) {
        for (int x = 0; x < w.width; ++x) n += all.depth.at(x0 + x, y0 + y) > 0;
      }
      if (n > most) most = n, w.x = x0, w.y = y0;
    }
  }
  windowed.set_window(in_window(kK, w));
  s.begin();
  windowed.record(s, raycaster, *volume, pose);
  s.submit_and_wait();
  const auto part = read_back(context(), windowed.level0());
  ASSERT_EQ(part.depth.width, w.width);
  std::size_t hits = 0, bad = 0;
  for (int y = 0; y < w.height; ++y) {
    for (int x = 0; x < w.width; ++x) {
      const float a = all.depth.at(w.x + x, w.y + y), b = part.depth.at(x, y);
      hits += b > 0;
      // The ray's direction is rounded differently ((x + corner - c) against (x - (c - corner))).
      bad += std::abs(a - b) > 1e-4f || glm::distance(all.normal.at(w.x + x, w.y + y), part.normal.at(x, y)) > 1e-3f;
    }
  }
  EXPECT_GT(hits, part.depth.size() / 6);
  EXPECT_LE(bad, part.depth.size() / 200) << bad << " of " << part.depth.size() << " rays differ";
  // Level 2: blocks of 4x4 level-0 pixels, the window's corner a multiple of 4 (8).
  const TrackingLevel coarse_all = whole.tracking()[2];
  const TrackingLevel coarse_part = windowed.tracking()[2];
  ASSERT_EQ(coarse_part.intrinsics.width, w.width / 4);
  const auto va = download_image<glm::vec4>(context(), *coarse_all.vertex, coarse_all.intrinsics.width, coarse_all.intrinsics.height);
  const auto vp = download_image<glm::vec4>(context(), *coarse_part.vertex, coarse_part.intrinsics.width, coarse_part.intrinsics.height);
  std::size_t coarse_bad = 0;
  for (int y = 0; y < vp.height; ++y) {
    for (int x = 0; x < vp.width; ++x) coarse_bad += glm::distance(va.at(w.x / 4 + x, w.y / 4 + y), vp.at(x, y)) > 1e-4f;
  }
  EXPECT_LE(coarse_bad, vp.size() / 50) << coarse_bad << " of " << vp.size() << " level-2 vertices differ";
}

// Fuses a synthetic frame into a 3.2 m volume of resolution^3 voxels and casts it from the
// frame's pose: the cast must give the fused depth back (median within a quarter voxel, 95 %
// within one).
void RaycastGpu::expect_cast_reproduces_fused_depth(int resolution) {
  const auto frame = make_synthetic_frame(test::fresh_seed(), kW, kH, 0.0f);
  Image<float> depth(kW, kH);
  for (std::size_t i = 0; i < depth.size(); ++i) depth.pixels[i] = static_cast<float>(frame.depth.pixels[i]) * 0.001f;
  engine::Buffer d(context(), depth.size() * 4, engine::MemoryIntent::DeviceLocal, "depth");
  engine::Buffer c(context(), depth.size() * 4, engine::MemoryIntent::DeviceLocal, "rgba");
  upload_image(context(), d, depth);
  upload_image(context(), c, frame.rgba);
  // Normals as fusion gets them: from the frame's vertex map.
  const auto normals = reference::normal_map(reference::vertex_map(depth, frame.intrinsics), PreprocessParams{});
  engine::Buffer n(context(), normals.size() * 16, engine::MemoryIntent::DeviceLocal, "normals");
  upload_image(context(), n, normals);
  const TsdfVolumeConfig config{resolution, 3.2, Pose(Eigen::Translation3d(-1.6, -1.6, 0.2)), 5.0, 100.0f};
  TsdfVolume volume(context(), config);
  TsdfIntegrator integrator(context(), frame.intrinsics);
  engine::Stream s(context());
  s.begin();
  volume.clear(s);
  s.barrier();
  integrator.record(s, volume, d, n, c, nullptr, Pose::Identity());
  s.submit_and_wait();
  const auto out = cast(volume, frame.intrinsics, Pose::Identity());
  test::write_figure("raycast_after_fusion_gray.png", io::intensity_preview(out.gray));
  test::write_figure("raycast_after_fusion_input.png", io::depth_preview(depth, 0.2f, 3.0f));
  // Pixels whose measured point lies inside the volume, away from its faces.
  std::vector<double> errors;
  std::size_t inside = 0;
  const double margin = 3 * volume.voxel_size();
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const double z = depth.at(x, y);
      if (z <= 0) continue;
      const Eigen::Vector3d p((x - double{frame.intrinsics.cx}) / double{frame.intrinsics.fx} * z,
                              (y - double{frame.intrinsics.cy}) / double{frame.intrinsics.fy} * z, z);
      const Eigen::Vector3d v = config.world_from_volume.inverse() * p;
      if ((v.array() < margin).any() || (v.array() > config.side - margin).any()) continue;
      ++inside;
      if (out.depth.at(x, y) > 0) errors.push_back(std::abs(double{out.depth.at(x, y)} - z));
    }
  }
  ASSERT_GT(inside, depth.size() / 3);
  // Rays that graze the table (the camera is level, 0.4 m above it, so it is seen nearly
  // edge-on and its projective band is thin) or a box's silhouette may miss: a few percent.
  ASSERT_GT(errors.size(), inside * 95 / 100) << "measured pixels inside the volume must be hit";
  std::sort(errors.begin(), errors.end());
  const double voxel = volume.voxel_size();
  EXPECT_LT(errors[errors.size() / 2], 0.25 * voxel) << "median error";
  EXPECT_LT(errors[errors.size() * 95 / 100], voxel) << "95th percentile";
}

TEST_F(RaycastGpu, FusingAFrameThenCastingFromItsPoseReproducesItsDepth) { expect_cast_reproduces_fused_depth(128); }

// 512^3: each word array of the 1 GiB volume is 2^27 texels, lavapipe's (and most GPUs')
// maxTexelBufferElements exactly, read by fusion and the ray caster through texel views.
TEST_F(RaycastGpu, A512VolumeReadThroughTexelViewsAtTheirLimitReproducesTheFusedDepthToo) {
  if (context().info().max_texel_buffer_elements < (1u << 27)) GTEST_SKIP() << "fewer than 2^27 texels per view";
  expect_cast_reproduces_fused_depth(512);
}

}  // namespace
}  // namespace slamm
