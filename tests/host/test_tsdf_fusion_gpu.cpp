// F, TSDF fusion, on the GPU against reference::integrate on random volumes, poses and frames.
// The reference visits every voxel; the GPU culls bricks first, so equality also shows that
// culling drops no voxel the frame updates.
#include <gtest/gtest.h>

#include <glm/gtc/packing.hpp>
#include <glm/packing.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "engine/stream.h"
#include "engine/transfer.h"
#include "host/core/gpu_image.h"
#include "host/core/pixel_window.h"
#include "host/slam/tsdf_integrator.h"
#include "host/slam/tsdf_reference.h"
#include "host/slam/tsdf_volume.h"
#include "tests/support/gpu_test.h"
#include "tests/support/random.h"

namespace slamm {
namespace {

constexpr int kW = 160, kH = 120;
const Intrinsics kK{150.0f, 150.0f, 79.5f, 59.5f, kW, kH};

Pose random_pose(std::mt19937& rng, double angle, double shift) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vector6d twist;
  for (int i = 0; i < 3; ++i) twist[i] = shift * g(rng);
  Eigen::Vector3d axis(g(rng), g(rng), g(rng));
  twist.tail<3>() = axis.normalized() * angle;
  return exp_se3(twist);
}

// A random observed state: tsdf in [-1, 1], weights 0..40 (a third unobserved), random colours;
// then half the bricks hold no surface (unobserved, or observed free space at tsdf 1), where
// fusion must leave free space alone.
TsdfGrid random_grid(std::mt19937& rng, int n, double side, const Pose& world_from_volume) {
  TsdfGrid grid(n, side / n, 5.0 * side / n);
  grid.world_from_volume = world_from_volume;
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (std::size_t i = 0; i < grid.count(); ++i) {
    const auto w = static_cast<float>(rng() % 60);
    grid.weight[i] = w < 20 ? 0.0f : w - 19.0f;
    grid.tsdf[i] = grid.weight[i] > 0 ? glm::unpackHalf1x16(glm::packHalf1x16(u(rng))) : 1.0f;
    grid.rgba[i] = grid.weight[i] > 0 ? (static_cast<std::uint32_t>(rng()) & 0x0fffffffu) : 0u;
  }
  const int bricks = n / SLAMM_BRICK;
  std::vector<int> empty(static_cast<std::size_t>(bricks * bricks * bricks));
  for (auto& e : empty) e = static_cast<int>(rng() % 4);  // 0, 1: keep; 2: unobserved; 3: free
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const int e = empty[static_cast<std::size_t>(((z / SLAMM_BRICK) * bricks + y / SLAMM_BRICK) * bricks + x / SLAMM_BRICK)];
        if (e < 2) continue;
        const std::size_t i = grid.index(x, y, z);
        if (e == 2 || grid.weight[i] == 0.0f) {
          grid.weight[i] = 0.0f;
          grid.tsdf[i] = 1.0f;
          grid.rgba[i] = 0u;
        } else {
          grid.tsdf[i] = 1.0f;
        }
      }
    }
  }
  return grid;
}

struct GridDiff {
  std::size_t bad = 0, changed = 0;
};

GridDiff compare(const TsdfGrid& gpu, const TsdfGrid& cpu, const TsdfGrid& before) {
  GridDiff d;
  for (std::size_t i = 0; i < cpu.count(); ++i) {
    d.changed += cpu.weight[i] != before.weight[i];
    const glm::vec4 a = glm::unpackUnorm4x8(gpu.rgba[i]), b = glm::unpackUnorm4x8(cpu.rgba[i]);
    const bool colour_ok = glm::all(glm::lessThanEqual(glm::abs(a - b), glm::vec4(1.01f / 255.0f)));
    const bool ok = gpu.weight[i] == cpu.weight[i] && std::abs(gpu.tsdf[i] - cpu.tsdf[i]) <= 2e-3f && colour_ok;
    d.bad += !ok;
  }
  return d;
}

// A frame of tilted planes, each over a vertical strip of the image, with their exact normals:
// most seen at a grazing angle, where a tile's depths span several bricks while its voxels
// lie in a thin slab around the plane (the slab culling bounds bricks by).
struct DepthFrame {
  Image<float> depth;
  Image<glm::vec4> normals;
};

DepthFrame random_planes(std::mt19937& rng, int width, int height, const Intrinsics& k) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  DepthFrame f{Image<float>(width, height, 0.0f), Image<glm::vec4>(width, height, glm::vec4(0.0f))};
  int x0 = 0;
  while (x0 < width) {
    const int x1 = std::min(width, x0 + 20 + static_cast<int>(u(rng) * 40));
    // A normal at 65-80 degrees to the view axis, facing the camera, through a point 1-1.8 m ahead.
    const double tilt = (65.0 + 15.0 * u(rng)) * M_PI / 180.0, azimuth = 2.0 * M_PI * u(rng);
    const Eigen::Vector3d n(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth), -std::cos(tilt));
    const double c = n.dot(Eigen::Vector3d(0.0, 0.0, 1.0 + 0.8 * u(rng)));
    for (int y = 0; y < height; ++y) {
      for (int x = x0; x < x1; ++x) {
        const Eigen::Vector3d ray((x - static_cast<double>(k.cx)) / static_cast<double>(k.fx),
                                  (y - static_cast<double>(k.cy)) / static_cast<double>(k.fy), 1.0);
        const double d = c / n.dot(ray);
        if (d < 0.4 || d > 3.0) continue;
        f.depth.at(x, y) = static_cast<float>(d);
        f.normals.at(x, y) = glm::vec4(static_cast<float>(n.x()), static_cast<float>(n.y()), static_cast<float>(n.z()), 1.0f);
      }
    }
    x0 = x1;
  }
  return f;
}

// The ids of the bricks the last fusion's culling kept.
std::vector<int> kept_brick_ids(engine::Context& context, const TsdfVolume& volume) {
  const auto kept = volume.kept_bricks(context);
  const auto list = engine::download<std::uint32_t>(context, volume.brick_list(), 4 + kept);
  std::vector<int> ids;
  for (std::uint32_t i = 0; i < kept; ++i) ids.push_back(static_cast<int>(list[4 + i] & ~SLAMM_BRICK_FUSES_FREE_SPACE));
  return ids;
}

// Voxels the reference updated in bricks the GPU's culling did not keep: culling's bounds must
// hold every voxel, not merely nearly all (the comparison below allows a few voxels whose
// projection falls within rounding of a pixel boundary to differ).
std::size_t updated_outside_kept_bricks(engine::Context& context, const TsdfVolume& volume, const TsdfGrid& before,
                                      const TsdfGrid& after) {
  std::vector<bool> is_kept(volume.bricks(), false);
  for (const int id : kept_brick_ids(context, volume)) is_kept[static_cast<std::size_t>(id)] = true;
  const int n = after.n, bricks = n / SLAMM_BRICK;
  std::size_t outside = 0;
  for (int z = 0; z < n; ++z) {
    for (int y = 0; y < n; ++y) {
      for (int x = 0; x < n; ++x) {
        const std::size_t i = after.index(x, y, z);
        if (after.weight[i] == before.weight[i] && after.tsdf[i] == before.tsdf[i]) continue;
        const auto brick = static_cast<std::size_t>(((z / SLAMM_BRICK) * bricks + y / SLAMM_BRICK) * bricks + x / SLAMM_BRICK);
        if (!is_kept[brick]) ++outside;
      }
    }
  }
  return outside;
}

class TsdfFusionGpu : public test::GpuTest {
 protected:
  std::mt19937 rng{test::fresh_seed()};
  TsdfIntegrator integrator{context(), kK};

  engine::Buffer device_from(const auto& image, const char* name) {
    engine::Buffer b(context(), image.size() * sizeof(image.pixels[0]), engine::MemoryIntent::DeviceLocal, name);
    upload_image(context(), b, image);
    return b;
  }

  // A frame of walls facing the camera at `depth`, one colour, on the host and the device.
  struct WallFrame {
    Image<std::uint32_t> rgba;
    Image<glm::vec4> facing;  // the walls' normal
    engine::Buffer d, nb, c;  // depth, normals, colour
  };
  WallFrame wall_frame(const Image<float>& depth) {
    const Image<std::uint32_t> rgba(kW, kH, 0xff204080u);
    const Image<glm::vec4> facing(kW, kH, glm::vec4(0.0f, 0.0f, -1.0f, 1.0f));
    return {rgba, facing, device_from(depth, "depth"), device_from(facing, "normals"), device_from(rgba, "rgba")};
  }

  // Fuses one frame of walls facing the camera into a cleared volume on both sides, checks the
  // voxels against the reference (none updated in a dropped brick), and returns the ids of the
  // bricks culling kept.
  std::vector<int> fuse_walls(const TsdfVolume& volume, const Image<float>& depth) {
    const WallFrame f = wall_frame(depth);
    engine::Stream s(context());
    s.begin();
    volume.clear(s);
    s.submit_and_wait();
    const TsdfGrid before = volume.download(context());  // all unobserved
    s.begin();
    integrator.record(s, volume, f.d, f.nb, f.c, nullptr, Pose::Identity());
    s.submit_and_wait();
    TsdfGrid cpu = before;
    reference::integrate(cpu, depth, f.facing, f.rgba, nullptr, kK, Pose::Identity(), {});
    const auto diff = compare(volume.download(context()), cpu, before);
    EXPECT_GT(diff.changed, 0u);
    EXPECT_LE(diff.bad, diff.changed / 1000 + 1) << diff.bad << " voxels differ of " << diff.changed << " updated";
    EXPECT_EQ(updated_outside_kept_bricks(context(), volume, before, cpu), 0u);
    return kept_brick_ids(context(), volume);
  }

  // Fuses two random frames into a random volume on both sides and compares. With a window,
  // the GPU fuses only the window's pixels (cropped images, the window's camera) and the
  // reference the whole frame: both with depth only well inside the window (as an object's
  // window has a margin around the object), since a voxel takes its colour from the pixel of
  // the nearest surface point, which may lie a truncation band beside its own pixel.
  void check(int n, const Image<std::uint32_t>* mask, const PixelWindow* window = nullptr,
             MaskUse use = MaskUse::contribute, bool all_free_space = false, bool planes = false) {
    if (window) integrator.set_window(in_window(kK, *window));
    // A 1.2 m volume about 1.3 m in front of the camera, randomly turned, partly outside the view.
    const Pose world_from_camera = random_pose(rng, 0.3, 0.05);
    Pose world_from_volume = world_from_camera * Eigen::Translation3d(-0.5, -0.6, 0.7) * random_pose(rng, 0.4, 0.0);
    const TsdfGrid before = random_grid(rng, n, 1.2, world_from_volume);
    TsdfVolumeConfig config{n, 1.2, world_from_volume, 5.0, 100.0f, all_free_space};
    TsdfVolume volume(context(), config);
    volume.upload(context(), before);
    TsdfGrid cpu = before;
    std::optional<engine::Buffer> mask_buffer;
    if (mask) mask_buffer.emplace(device_from(*mask, "mask"));
    for (int frame = 0; frame < 2; ++frame) {
      DepthFrame seen = planes ? random_planes(rng, kW, kH, kK)
                               : DepthFrame{test::random_depth_m(rng, kW, kH), test::random_normals(rng, kW, kH)};
      Image<float>& depth = seen.depth;
      const Image<glm::vec4>& normals = seen.normals;
      const auto rgba = test::random_rgba(rng, kW, kH);
      const Pose pose = world_from_camera * random_pose(rng, 0.02, 0.02);
      if (window) {
        for (int y = 0; y < kH; ++y) {
          for (int x = 0; x < kW; ++x) {
            constexpr int kMargin = 24;  // a truncation band (0.125 m) at 1.3 m is 14 pixels, more at a slant
            const bool inside = x >= window->x + kMargin && x < window->x + window->width - kMargin &&
                                y >= window->y + kMargin && y < window->y + window->height - kMargin;
            if (!inside) depth.at(x, y) = 0.0f;
          }
        }
      }
      const TsdfGrid cpu_before = cpu;
      reference::integrate(cpu, depth, normals, rgba, mask, kK, pose, {.heal = use == MaskUse::heal, .all_free_space = all_free_space});
      const PixelWindow all = window ? *window : full_window(kK);
      const auto d = device_from(crop(depth, all), "depth");
      const auto nb = device_from(crop(normals, all), "normals");
      const auto c = device_from(crop(rgba, all), "rgba");
      engine::Stream s(context());
      s.begin();
      integrator.record(s, volume, d, nb, c, mask_buffer ? &*mask_buffer : nullptr, pose, {}, use);
      s.submit_and_wait();
      EXPECT_LT(volume.kept_bricks(context()), volume.bricks()) << "culling kept every brick";
      EXPECT_GT(volume.kept_bricks(context()), 0u);
      EXPECT_EQ(updated_outside_kept_bricks(context(), volume, cpu_before, cpu), 0u) << "culling dropped a brick the frame updates";
    }
    const TsdfGrid gpu = volume.download(context());
    const auto diff = compare(gpu, cpu, before);
    // Brick flags as fusion left them: exactly which bricks hold a surface; region flags may
    // stay set after their surface left (conservative) but must be set wherever one is.
    const auto flags = engine::download<std::uint32_t>(context(), volume.brick_flags(), volume.bricks() + volume.regions());
    const auto exact = brick_flags(gpu);
    ASSERT_EQ(flags.size(), exact.size());
    std::size_t wrong_bricks = 0, missing_regions = 0;
    for (std::size_t i = 0; i < exact.size(); ++i) {
      if (i < volume.bricks()) wrong_bricks += flags[i] != exact[i];
      else missing_regions += exact[i] != 0u && flags[i] == 0u;
    }
    EXPECT_EQ(wrong_bricks, 0u);
    EXPECT_EQ(missing_regions, 0u);
    std::printf("[ fusion   ] n=%d: %zu voxels updated, %zu differ, %u of %u bricks kept\n", n, diff.changed, diff.bad,
                volume.kept_bricks(context()), volume.bricks());
    EXPECT_GT(diff.changed, cpu.count() / (window ? 200 : 50)) << "the frames should update a fair share of the volume";
    // Voxels whose projection lies within float rounding of a pixel boundary may pick the
    // neighbouring pixel on one side only: at most 0.1 % of the updated voxels.
    EXPECT_LE(diff.bad, diff.changed / 1000 + 1) << diff.bad << " voxels differ of " << diff.changed << " updated";
  }
};

TEST_F(TsdfFusionGpu, MatchesReferenceOnRandomVolumesAndFrames) { check(64, nullptr); }

TEST_F(TsdfFusionGpu, MatchesReferenceOnPlanesSeenAtGrazingAngles) {
  check(64, nullptr, nullptr, MaskUse::contribute, false, true);
}

TEST_F(TsdfFusionGpu, FusingFreeSpaceEverywhereMatchesTheReference) {
  check(64, nullptr, nullptr, MaskUse::contribute, true);
}

TEST_F(TsdfFusionGpu, MaskRestrictsThePixelsThatContribute) {
  Image<std::uint32_t> mask(kW, kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) mask.at(x, y) = (x > kW / 3 && x < 2 * kW / 3 && y > kH / 4) ? 1u : 0u;
  }
  check(48, &mask);
}

// Healing S_0: 0 skips a pixel, 1 fuses it, 2 makes its voxels forget what they held first;
// random blocks of each over the random volume (whose voxels hold random weights and colours).
TEST_F(TsdfFusionGpu, AHealingMaskMakesTheVoxelsOfChangedPixelsForgetWhatTheyHeld) {
  Image<std::uint32_t> mask(kW, kH);
  constexpr int kCols = (kW + 15) / 16, kRows = (kH + 15) / 16;
  std::vector<std::uint32_t> blocks(static_cast<std::size_t>(kCols * kRows));
  for (auto& b : blocks) b = static_cast<std::uint32_t>(rng() % 3);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) mask.at(x, y) = blocks[static_cast<std::size_t>((y / 16) * kCols + x / 16)];
  }
  check(48, &mask, nullptr, MaskUse::heal);
}

TEST_F(TsdfFusionGpu, AWindowOfTheImageFusesLikeTheWholeFrameWithNothingOutside) {
  // An object's window: its corner and size multiples of 8, off the image's centre.
  const PixelWindow window{8 + 8 * static_cast<int>(rng() % 4), 8 + 8 * static_cast<int>(rng() % 3), 96, 72};
  check(48, nullptr, &window);
}

TEST_F(TsdfFusionGpu, AFlatWallFusedTwiceCarvesFreeSpaceOnlyInBricksThatHoldItsSurface) {
  // A wall at 1 m straight ahead: voxels in the band read eta / mu, at the wall ~0. Free space
  // (eta >= mu) is fused only in bricks that held a surface before the frame: none the first
  // time, the wall's bricks the second.
  TsdfVolumeConfig config{64, 1.28, Pose(Eigen::Translation3d(-0.64, -0.64, 0.5)), 4.0, 100.0f};
  TsdfVolume volume(context(), config);
  const WallFrame f = wall_frame(Image<float>(kW, kH, 1.0f));
  const auto& [rgba, facing, d, nb, c] = f;
  engine::Stream s(context());
  s.begin();
  volume.clear(s);
  s.barrier();
  integrator.record(s, volume, d, nb, c, nullptr, Pose::Identity());
  s.submit_and_wait();
  // The voxel column through the image centre: z index k has its centre at 0.5 + (k + 0.5) * 0.02.
  const double mu = volume.truncation();
  const auto eta_at = [&](int k) { return 1.0 - (0.5 + (k + 0.5) * volume.voxel_size()); };
  std::set<int> wall_bricks;
  const TsdfGrid once = volume.download(context());
  for (int k = 0; k < 64; ++k) {
    const double eta = eta_at(k);
    const std::size_t i = once.index(32, 32, k);
    if (eta < -mu || eta >= mu) {
      EXPECT_EQ(once.weight[i], 0.0f) << "outside the band at eta=" << eta;
    } else {
      EXPECT_EQ(once.weight[i], 1.0f) << eta;
      EXPECT_NEAR(once.tsdf[i], eta / mu, 2e-3) << eta;
      wall_bricks.insert(k / SLAMM_BRICK);
    }
  }
  ASSERT_FALSE(wall_bricks.empty());
  s.begin();
  integrator.record(s, volume, d, nb, c, nullptr, Pose::Identity());
  s.submit_and_wait();
  const TsdfGrid twice = volume.download(context());
  int carved = 0;
  for (int k = 0; k < 64; ++k) {
    const double eta = eta_at(k);
    const std::size_t i = twice.index(32, 32, k);
    if (eta < -mu) {
      EXPECT_EQ(twice.weight[i], 0.0f) << "behind the band at eta=" << eta;
    } else if (eta < mu) {
      EXPECT_EQ(twice.weight[i], 2.0f) << eta;
      EXPECT_NEAR(twice.tsdf[i], eta / mu, 2e-3) << eta;
    } else if (wall_bricks.count(k / SLAMM_BRICK) != 0) {
      EXPECT_EQ(twice.weight[i], 1.0f) << "free space in a brick of the wall, eta=" << eta;
      EXPECT_EQ(twice.tsdf[i], 1.0f);
      ++carved;
    } else {
      EXPECT_EQ(twice.weight[i], 0.0f) << "free space in an empty brick, eta=" << eta;
    }
  }
  EXPECT_GT(carved, 0) << "no free voxel shares a brick with the band";
}

TEST_F(TsdfFusionGpu, CullingDropsTheBricksBetweenANearSurfaceAndAFarOneBesideIt) {
  // The left half of the image sees a wall at 0.6 m, the right half one at 1.7 m, the step on a
  // tile boundary. A brick that projects across the step but lies between the two bands holds
  // nothing this frame updates; culling must drop it (bounding a brick by all the tiles it
  // covers taken together kept it), and still fuse every voxel the reference does.
  TsdfVolumeConfig config{64, 1.28, Pose(Eigen::Translation3d(-0.6, -0.64, 0.5)), 4.0, 100.0f};
  const TsdfVolume volume(context(), config);
  Image<float> depth(kW, kH, 1.7f);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW / 2; ++x) depth.at(x, y) = 0.6f;
  }
  static_assert((kW / 2) % SLAMM_DEPTH_TILE == 0, "the step must lie on a tile boundary");
  // Bricks wholly beyond the near wall's band (0.6 m + 2 mu: its voxels' depth may blend up to
  // mu) and wholly in front of the far wall's (1.7 m - 2 mu).
  const double mu = volume.truncation(), side = SLAMM_BRICK * volume.voxel_size();
  const int bricks = 64 / SLAMM_BRICK;
  int in_gap = 0, across_step = 0;
  for (const int id : fuse_walls(volume, depth)) {
    const int bx = id % bricks, bz = id / (bricks * bricks);
    const double z_min = 0.5 + bz * side, z_max = z_min + side;
    if (z_min > 0.6 + 2 * mu + 1e-3 && z_max < 1.7 - 2 * mu - 1e-3) ++in_gap;
    // The step (image x = 80) is at world x 0.0033 z: inside the bricks of the column with
    // world x from -0.12 to 0.04.
    const double x0 = -0.6 + bx * side;
    if (x0 < 0.0 && x0 + side > 0.0) ++across_step;
  }
  EXPECT_EQ(in_gap, 0) << "kept bricks between the two bands";
  EXPECT_GT(across_step, 0) << "no kept brick straddles the step, so the test shows nothing";
}

TEST_F(TsdfFusionGpu, CullingDropsTheBricksNearTheCameraInFrontOfEverySurface) {
  // A wall at 1.2 m and a volume reaching from 2 cm in front of the camera: bricks that near
  // cover more of the image than culling reads tile by tile, and none of them holds a voxel the
  // frame updates (the band starts at 1.2 m - 2 mu). Culling must drop them, by the frame's
  // bounds.
  TsdfVolumeConfig config{64, 1.28, Pose(Eigen::Translation3d(-0.64, -0.64, 0.02)), 4.0, 100.0f};
  const TsdfVolume volume(context(), config);
  const double side = SLAMM_BRICK * volume.voxel_size();
  const int bricks = 64 / SLAMM_BRICK;
  const auto kept = fuse_walls(volume, Image<float>(kW, kH, 1.2f));
  int in_front = 0;
  for (const int id : kept) {
    const double z_max = 0.02 + (id / (bricks * bricks) + 1) * side;
    if (z_max < 1.2 - 2 * volume.truncation()) ++in_front;
  }
  EXPECT_EQ(in_front, 0) << "kept bricks in front of the wall's band";
  EXPECT_FALSE(kept.empty());
}

}  // namespace
}  // namespace slamm
