// The level-set shaders (L and H, shaders/levelset) against their CPU reference
// (host/objects/level_set_reference.cpp) on fresh random input at sizes that leave partial
// workgroups, with poisoned outputs; LevelSet's ping-pong bookkeeping across domain changes;
// and the whole 2D model (histograms, posteriors, G, L with re-initialisation, H) segmenting a
// synthetic blob.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <iostream>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "engine/stream.h"
#include "host/core/gpu_image.h"
#include "host/objects/colour_histograms.h"
#include "host/objects/level_set.h"
#include "host/objects/level_set_kernels.h"
#include "host/objects/level_set_reference.h"
#include "host/objects/mask_image.h"
#include "host/objects/signed_distance.h"
#include "host/objects/tracking_domain.h"
#include "tests/support/compare.h"
#include "tests/support/figures.h"
#include "tests/support/gpu_test.h"
#include "tests/support/seed.h"

namespace slamm::objects {
namespace {

using engine::Buffer;
using engine::MemoryIntent;

// Not multiples of the 16x8 workgroup.
constexpr int kW = 203, kH = 157;

// One iteration: phi is tens of pixels at most and the GPU's atan/sin/division differ from the
// CPU's by a few ulps, which the step scales by at most time_step * (data + flux) ~ 10.
const test::Tolerance kOneStep{1e-4f, 1e-5f};

float uniform(std::mt19937& rng, float lo, float hi) {
  return std::uniform_real_distribution<float>(lo, hi)(rng);
}

// phi shaped like a level set (the signed distance of a few random discs) plus noise, so that
// the stencil sees both |grad phi| near 1 and far from it, and a flat patch (|grad phi| = 0).
Image<float> random_phi(std::mt19937& rng, int w, int h) {
  Image<std::uint32_t> discs(w, h);
  for (int k = 0; k < 3; ++k) {
    const float cx = uniform(rng, 0.0f, static_cast<float>(w)),
                cy = uniform(rng, 0.0f, static_cast<float>(h));
    const float r = uniform(rng, 8.0f, 30.0f);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        if (std::hypot(static_cast<float>(x) - cx, static_cast<float>(y) - cy) <= r)
          discs.at(x, y) = 1;
      }
    }
  }
  Image<float> phi = signed_distance(discs);
  for (auto& v : phi.pixels) v += uniform(rng, -0.4f, 0.4f);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 6; ++x) phi.at(w / 2 + x, h / 2 + y) = 2.0f;
  }
  return phi;
}

// Random posteriors, with some colours that only one model has seen (one posterior 0) and some
// that neither has (both 0: the denominator's floor).
Image<glm::vec2> random_posteriors(std::mt19937& rng, int w, int h) {
  Image<glm::vec2> post(w, h);
  for (auto& p : post.pixels) {
    p = {uniform(rng, 0.0f, 3.0f), uniform(rng, 0.0f, 3.0f)};
    const float r = uniform(rng, 0.0f, 1.0f);
    if (r < 0.05f)
      p = {0.0f, 0.0f};
    else if (r < 0.10f)
      p.x = 0.0f;
    else if (r < 0.15f)
      p.y = 0.0f;
  }
  return post;
}

// A domain whose box is a strict part of the image (an inflated random polygon).
TrackingDomain random_domain(std::mt19937& rng, int w, int h) {
  std::vector<cv::Point> polygon;
  for (int k = 0; k < 5; ++k) {
    polygon.emplace_back(static_cast<int>(uniform(rng, 0.2f, 0.8f) * static_cast<float>(w)),
                         static_cast<int>(uniform(rng, 0.2f, 0.8f) * static_cast<float>(h)));
  }
  return inflate_contour(polygon, w, h, uniform(rng, 5.0f, 15.0f));
}

class LevelSetGpu : public test::GpuTest {
 protected:
  LevelSetKernels kernels{context()};
  LevelSetParams params;
  std::mt19937 rng{test::fresh_seed()};

  // Records fn after a poison fill of `out` and waits.
  template <class Fn>
  void run_poisoned(const Buffer& out, Fn&& fn) {
    engine::Stream s(context());
    s.begin();
    s.fill(out, test::kPoison);
    s.barrier();
    fn(s);
    s.submit_and_wait();
  }
};

TEST_F(LevelSetGpu, OneIterationMatchesReference) {
  const auto phi = random_phi(rng, kW, kH);
  const auto post = random_posteriors(rng, kW, kH);
  auto domain = random_domain(rng, kW, kH);
  // The window must leave partial workgroups too; redraw in the rare case it does not.
  while (domain.box.width % 16 == 0 && domain.box.height % 8 == 0)
    domain = random_domain(rng, kW, kH);
  ASSERT_LT(domain.box.area(), kW * kH);
  // Stronger weights than the defaults, so that every term moves phi visibly.
  params.curvature_weight = 0.5f;
  const auto push = make_push(params, kW, kH, domain.box);
  Buffer in = device_from(phi, "phi in"), p = device_from(post, "posteriors"),
         d = device_from(domain.mask, "domain");
  Buffer out(context(), phi.size() * sizeof(float), MemoryIntent::DeviceLocal, "phi out");
  run_poisoned(out, [&](engine::Stream& s) { kernels.evolve(s, push, in, p, d, out); });
  const auto gpu = download_image<float>(context(), out, kW, kH);
  const auto cpu = reference::evolve_once(phi, post, domain.mask, push);

  const cv::Rect box = domain.box;
  Image<float> gpu_box(box.width, box.height), cpu_box(box.width, box.height);
  std::size_t poison_inside = 0, written_outside = 0, moved = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const bool poison = std::bit_cast<std::uint32_t>(gpu.at(x, y)) == test::kPoison;
      if (!box.contains({x, y})) {
        written_outside += !poison;
        continue;
      }
      poison_inside += poison;
      gpu_box.at(x - box.x, y - box.y) = gpu.at(x, y);
      cpu_box.at(x - box.x, y - box.y) = cpu.at(x, y);
      moved += domain.mask.at(x, y) != 0 && std::abs(cpu.at(x, y) - phi.at(x, y)) > 1e-3f;
    }
  }
  EXPECT_EQ(poison_inside, 0u) << "pixels of the window left unwritten";
  EXPECT_EQ(written_outside, 0u) << "pixels outside the window written";
  EXPECT_TRUE(test::images_match(gpu_box, cpu_box, test::scalar_near(kOneStep)));
  EXPECT_GT(moved, static_cast<std::size_t>(cv::countNonZero(to_mat(domain.mask))) / 2)
      << "the step should change phi across the domain";
}

TEST_F(LevelSetGpu, HeavisideMatchesReference) {
  auto phi = random_phi(rng, kW, kH);
  // Exact zeros of either sign are foreground, NaN is background.
  for (int x = 0; x < 20; ++x) phi.at(x, 0) = x % 2 ? 0.0f : -0.0f;
  phi.at(0, 1) = std::numeric_limits<float>::quiet_NaN();
  Buffer in = device_from(phi, "phi");
  Buffer mask(context(), phi.size() * 4, MemoryIntent::DeviceLocal, "mask");
  const auto push = make_push(params, kW, kH, cv::Rect(0, 0, kW, kH));
  run_poisoned(mask, [&](engine::Stream& s) { kernels.heaviside(s, push, in, mask); });
  const auto gpu = download_image<std::uint32_t>(context(), mask, kW, kH);
  const auto cpu = reference::heaviside_mask(phi);
  EXPECT_EQ(gpu.pixels, cpu.pixels);
  EXPECT_EQ(cpu.at(0, 0), 1u);
  EXPECT_EQ(cpu.at(0, 1), 0u);
}

// LevelSet keeps its two buffers equal outside the box, so iterations under a changed domain
// (a different box) still equal the reference applied to the whole image.
TEST_F(LevelSetGpu, IterationsAcrossDomainChangesMatchReference) {
  auto phi = random_phi(rng, kW, kH);
  const auto post = random_posteriors(rng, kW, kH);
  const auto first = random_domain(rng, kW, kH), second = random_domain(rng, kW, kH);
  LevelSet ls(context(), kernels, kW, kH);
  ls.set_phi(phi);
  ls.set_posteriors(post);
  engine::Stream s(context());
  for (const auto* domain : {&first, &second}) {
    ls.set_domain(*domain);
    s.begin();
    ls.record_iterations(s, 3, params);
    s.submit_and_wait();
    const auto push = make_push(params, kW, kH, domain->box);
    for (int i = 0; i < 3; ++i) phi = reference::evolve_once(phi, post, domain->mask, push);
  }
  ASSERT_EQ(s.timings().size(), 1u);
  EXPECT_EQ(s.timings()[0].name, "levelset");
  // Six steps compound the one-step rounding differences.
  EXPECT_TRUE(test::images_match(ls.read_phi(), phi, test::scalar_near({1e-3f, 1e-4f})));
}

// A noisy red blob (a disc with a wavy outline) on a noisy green background.
struct BlobScene {
  Image<std::uint32_t> rgba;
  Image<std::uint32_t> truth;    // the blob
  Image<std::uint32_t> initial;  // a smaller circle, off the blob's centre
};

std::uint32_t noisy_rgba(std::mt19937& rng, float r, float g, float b) {
  std::normal_distribution<float> noise(0.0f, 18.0f);
  const auto channel = [&](float v) {
    return static_cast<std::uint32_t>(
        std::clamp(static_cast<int>(std::lround(v + noise(rng))), 0, 255));
  };
  return channel(r) | channel(g) << 8 | channel(b) << 16 | 0xff000000u;
}

BlobScene blob_scene(std::mt19937& rng, int w, int h) {
  const float cx = 0.5f * static_cast<float>(w) + uniform(rng, -5.0f, 5.0f);
  const float cy = 0.5f * static_cast<float>(h) + uniform(rng, -5.0f, 5.0f);
  const float radius = 0.27f * static_cast<float>(std::min(w, h)),
              phase = uniform(rng, 0.0f, 6.28f);
  const float shift = uniform(rng, 0.0f, 6.28f);
  BlobScene scene{Image<std::uint32_t>(w, h), Image<std::uint32_t>(w, h),
                  Image<std::uint32_t>(w, h)};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float dx = static_cast<float>(x) - cx, dy = static_cast<float>(y) - cy;
      const float angle = std::atan2(dy, dx);
      const float edge =
          radius * (1.0f + 0.15f * std::sin(3.0f * angle + phase) + 0.08f * std::cos(5.0f * angle));
      const bool inside = std::hypot(dx, dy) <= edge;
      scene.truth.at(x, y) = inside;
      scene.rgba.at(x, y) = inside ? noisy_rgba(rng, 200, 60, 50) : noisy_rgba(rng, 70, 140, 90);
      // Radius R/2, its centre R/4 away: inside the blob, whose outline is at least 0.77 R out.
      const float ix = dx - 0.25f * radius * std::cos(shift),
                  iy = dy - 0.25f * radius * std::sin(shift);
      scene.initial.at(x, y) = std::hypot(ix, iy) <= 0.5f * radius;
    }
  }
  return scene;
}

double iou(const Image<std::uint32_t>& a, const Image<std::uint32_t>& b) {
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    both += a.pixels[i] && b.pixels[i];
    either += a.pixels[i] || b.pixels[i];
  }
  return static_cast<double>(both) / static_cast<double>(either);
}

// The image with the pixels outside the mask darkened and the mask's outline in white, for a
// person to look at: blob pixels the mask missed show as dark red.
cv::Mat3b overlay(const Image<std::uint32_t>& rgba, const Image<std::uint32_t>& mask) {
  cv::Mat3b bgr(rgba.height, rgba.width);
  for (int y = 0; y < rgba.height; ++y) {
    for (int x = 0; x < rgba.width; ++x) {
      const std::uint32_t c = rgba.at(x, y);
      const cv::Vec3b pixel(static_cast<uchar>(c >> 16), static_cast<uchar>(c >> 8),
                            static_cast<uchar>(c));
      bgr(y, x) = mask.at(x, y) ? pixel : pixel / 3;
    }
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(to_mat(mask), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::drawContours(bgr, contours, -1, cv::Scalar(255, 255, 255), 1);
  return bgr;
}

TEST_F(LevelSetGpu, SegmentsASyntheticBlob) {
  const auto scene = blob_scene(rng, kW, kH);
  ASSERT_LT(iou(scene.initial, scene.truth), 0.5);
  // The matched contour would be the initial region: Omega is it inflated, and must hold the blob.
  const auto domain = inflate_mask(scene.initial, 45.0f);
  for (std::size_t i = 0; i < scene.truth.size(); ++i) {
    ASSERT_TRUE(!scene.truth.pixels[i] || domain.mask.pixels[i]) << "the blob leaves the domain";
  }
  const auto histograms = build_histograms(scene.rgba, scene.initial, domain.mask);

  LevelSet ls(context(), kernels, kW, kH);
  ls.set_phi(signed_distance(scene.initial));
  ls.set_domain(domain);
  ls.set_posteriors(posteriors(histograms, scene.rgba));
  engine::Stream s(context());
  ls.evolve(s, 300, params);
  const auto mask = ls.read_mask();
  const double score = iou(mask, scene.truth);
  std::cout << "IoU with the blob after 300 iterations: " << score << "\n";
  RecordProperty("iou", std::to_string(score));
  test::write_figure("levelset_blob.png", overlay(scene.rgba, mask));
  EXPECT_GT(score, 0.95);
}

// Not a pass/fail check: the per-iteration GPU time at 640x480 with Omega the whole image.
TEST_F(LevelSetGpu, ReportsIterationTimeAt640x480) {
  constexpr int w = 640, h = 480, iterations = 20;
  LevelSet ls(context(), kernels, w, h);
  ls.set_phi(random_phi(rng, w, h));
  ls.set_posteriors(random_posteriors(rng, w, h));
  ls.set_domain({Image<std::uint32_t>(w, h, 1u), cv::Rect(0, 0, w, h)});
  engine::Stream s(context());
  s.begin();
  ls.record_iterations(s, iterations, params);
  s.submit_and_wait();
  ASSERT_EQ(s.timings().size(), 1u);
  const double ms = s.timings()[0].ms / iterations;
  std::cout << "level-set iteration at 640x480: " << ms << " ms\n";
  RecordProperty("ms_per_iteration_640x480", std::to_string(ms));
}

}  // namespace
}  // namespace slamm::objects
