// Gamma, motion verification: the per-pixel comparison on the GPU against its CPU reference on
// fresh random input (a size that leaves partial workgroups), and the host's cleaning and
// contour extraction on hand-made code images.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "engine/stream.h"
#include "host/core/gpu_image.h"
#include "host/verify/motion_contours.h"
#include "host/verify/motion_detector.h"
#include "host/verify/motion_reference.h"
#include "tests/support/gpu_test.h"
#include "tests/support/random.h"

namespace slamm {
namespace {

constexpr int kW = 214, kH = 126;

// Model (v) and live (l) depth and intensity, and an exclusion mask.
struct Frames {
  Image<float> dv{kW, kH}, iv{kW, kH}, dl{kW, kH}, il{kW, kH};
  Image<std::uint32_t> exclude{kW, kH};
};

class MotionGpu : public test::GpuTest {
 protected:
  std::mt19937 rng{test::fresh_seed()};
  Intrinsics k{500, 500, kW / 2.0f, kH / 2.0f, kW, kH};

  // Model and live depth that agree on 40 % of the pixels (within 3 mm), differ by up to
  // 10 cm either way on the rest, with 10 % of each missing; random intensities.
  Frames random_frames() {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    Frames f;
    for (std::size_t i = 0; i < f.dv.size(); ++i) {
      const float z = 0.5f + 2.5f * u(rng);
      const float change = u(rng) < 0.4f ? 0.003f * (2 * u(rng) - 1) : 0.1f * (2 * u(rng) - 1);
      f.dv.pixels[i] = u(rng) < 0.1f ? 0.0f : z;
      f.dl.pixels[i] = u(rng) < 0.1f ? 0.0f : z + change;
      f.iv.pixels[i] = u(rng);
      f.il.pixels[i] = u(rng);
      f.exclude.pixels[i] = u(rng) < 0.1f ? 1u : 0u;
    }
    return f;
  }
};

// GPU and CPU may round noise_z2 * z^2 differently (fused multiply-add): a pixel whose depth
// change lies within 1e-5 m of its threshold may go either way.
bool knife_edge(const Frames& f, const gpu::MotionPush& push, std::size_t i) {
  const float dl = f.dl.pixels[i];
  const float threshold = std::max(push.min_depth_diff, push.noise_z2 * dl * dl);
  return std::abs(std::abs(f.dv.pixels[i] - dl) - threshold) < 1e-5f;
}

TEST_F(MotionGpu, CodesMatchTheReference) {
  for (const bool exclude : {false, true}) {
    const Frames f = random_frames();
    MotionParams params;
    params.noise_z2 = 0.01f;  // the z^2 term wins beyond 1.22 m: both branches of the threshold run
    MotionDetector detector(context(), k, params);
    RaycastMaps view(context(), k);
    upload_image(context(), view.depth, f.dv);
    upload_image(context(), view.intensity, f.iv);
    engine::Buffer dl(context(), f.dl.size() * 4, engine::MemoryIntent::DeviceLocal, "live depth");
    engine::Buffer il(context(), f.il.size() * 4, engine::MemoryIntent::DeviceLocal, "live intensity");
    engine::Buffer ex(context(), f.exclude.size() * 4, engine::MemoryIntent::DeviceLocal, "exclude");
    upload_image(context(), dl, f.dl);
    upload_image(context(), il, f.il);
    upload_image(context(), ex, f.exclude);

    engine::Stream s(context());
    s.begin();
    s.fill(detector.codes(), test::kPoison);
    s.barrier();
    detector.record(s, view, dl, il, exclude ? &ex : nullptr);
    s.submit_and_wait();
    const auto gpu = detector.read_back();

    const auto push = motion_push(params, kW, kH, exclude);
    const auto cpu = motion_codes_reference({&f.dv, &f.iv, &f.dl, &f.il, &f.exclude}, push);
    std::size_t mismatches = 0, edges = 0;
    std::array<std::size_t, 4> seen{};
    for (std::size_t i = 0; i < cpu.size(); ++i) {
      ASSERT_LT(gpu.pixels[i], 4u) << "pixel " << i << " holds no motion code";
      ++seen[gpu.pixels[i]];
      if (gpu.pixels[i] == cpu.pixels[i]) continue;
      if (knife_edge(f, push, i)) {
        ++edges;
      } else {
        ++mismatches;
      }
    }
    EXPECT_EQ(mismatches, 0u) << "exclude " << exclude;
    EXPECT_LT(edges, 5u);
    // Every verdict occurs, so the comparison cannot pass by writing one value everywhere.
    for (std::size_t code = 0; code < seen.size(); ++code) EXPECT_GT(seen[code], 100u) << "code " << code;
  }
}

// A code image: a 40x30 block that arrived, a 12x12 block that left (below d1 = 300 after
// cleaning), salt noise, and a one-pixel seam, which the opening removes.
Image<std::uint32_t> hand_made_codes() {
  Image<std::uint32_t> codes(160, 120, SLAMM_MOTION_NONE);
  for (int y = 20; y < 50; ++y)
    for (int x = 30; x < 70; ++x) codes.at(x, y) = SLAMM_MOTION_NEARER;
  for (int y = 32; y < 38; ++y) codes.at(50, y) = SLAMM_MOTION_NONE;  // a dropout inside: closing fills it
  for (int y = 80; y < 92; ++y)
    for (int x = 100; x < 112; ++x) codes.at(x, y) = SLAMM_MOTION_FARTHER;
  for (int i = 0; i < 40; ++i) codes.at((i * 37) % 160, 60 + (i * 11) % 15) = SLAMM_MOTION_APPEARANCE;
  for (int x = 0; x < 160; ++x) codes.at(x, 110) = SLAMM_MOTION_FARTHER;
  return codes;
}

TEST(MotionRegions, KeepsTheRegionsOfAtLeastD1PixelsAndOutlinesThem) {
  const MotionParams params;  // open 2, close 3, d1 300
  const auto result = motion_regions(hand_made_codes(), params);
  ASSERT_EQ(result.regions.size(), 1u);
  const MotionRegion& r = result.regions[0];
  EXPECT_NEAR(r.pixels, 40 * 30, 60);  // the opening rounds the block's corners
  EXPECT_GT(r.nearer, 1100);
  EXPECT_EQ(r.farther, 0);
  EXPECT_EQ(r.box, cv::Rect(30, 20, 40, 30));
  // Teh-Chin reduces the block's outline to a handful of points close to its corners.
  EXPECT_LE(r.contour.size(), 16u);
  EXPECT_GE(r.contour.size(), 4u);
  EXPECT_NEAR(cv::contourArea(r.contour), 39.0 * 29.0, 80.0);
  EXPECT_EQ(cv::countNonZero(result.mask), r.pixels);
  EXPECT_EQ(result.mask(55, 100), 0);  // the small block is not in the mask
}

TEST(MotionRegions, LowerD1KeepsTheSmallRegionToo) {
  MotionParams params;
  params.min_pixels = 100;
  const auto result = motion_regions(hand_made_codes(), params);
  ASSERT_EQ(result.regions.size(), 2u);
  EXPECT_GT(result.regions[0].pixels, result.regions[1].pixels);
  EXPECT_GT(result.regions[1].farther, 100);
}

TEST(MotionRegions, NoMotionGivesNoRegions) {
  const auto result = motion_regions(Image<std::uint32_t>(64, 48, SLAMM_MOTION_NONE), MotionParams{});
  EXPECT_TRUE(result.regions.empty());
  EXPECT_EQ(cv::countNonZero(result.mask), 0);
  EXPECT_THROW(motion_regions(Image<std::uint32_t>{}, MotionParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace slamm
