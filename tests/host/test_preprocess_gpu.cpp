// Every preprocess shader against its CPU reference (host/slam/preprocess_reference.cpp): on
// fresh random input at a size that leaves partial workgroups, and the whole stage on real
// Kinect frames. Outputs are poisoned first, so an element a kernel forgets to write fails.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <utility>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "engine/stream.h"
#include "host/core/gpu_image.h"
#include "host/io/frame_folder.h"
#include "host/slam/preprocess_kernels.h"
#include "host/slam/preprocess_readback.h"
#include "host/slam/preprocess_reference.h"
#include "host/slam/preprocessor.h"
#include "host/slam/scene_slam.h"
#include "tests/support/compare.h"
#include "tests/support/data.h"
#include "tests/support/gpu_test.h"
#include "tests/support/random.h"

namespace slamm {
namespace {

using engine::Buffer;
using engine::MemoryIntent;
using test::Tolerance;

// Not multiples of the 16x8 workgroup, and even so that pyramid levels divide exactly.
constexpr int kW = 214, kH = 126;

// Depth: float32 rounding differs between the GPU's and the CPU's exp/division; 1e-5 m is
// 10 um, far below a Kinect's 1 mm quantisation.
const Tolerance kDepth{1e-5f, 1e-6f};
const Tolerance kUnit{2e-5f, 0.0f};  // intensities in [0,1], unit normals

// A normal of a surface seen almost edge-on may be oriented either way: accept the flip only
// when the reference normal is within 1e-3 of perpendicular to the viewing ray.
bool normals_near(const glm::vec4& gpu, const glm::vec4& cpu, const glm::vec4& vertex) {
  if (test::vec4_near(kUnit)(gpu, cpu)) return true;
  const bool edge_on = cpu.w > 0 && std::abs(glm::dot(glm::vec3(cpu), glm::normalize(glm::vec3(vertex)))) < 1e-3f;
  return edge_on && test::vec4_near(kUnit)(glm::vec4(-glm::vec3(gpu), gpu.w), cpu);
}

class PreprocessGpu : public test::GpuTest {
 protected:
  PreprocessParams params;
  PreprocessKernels kernels{context(), params};
  std::mt19937 rng{test::fresh_seed()};

  Buffer device(std::size_t bytes, const char* name) {
    return Buffer(context(), bytes, MemoryIntent::DeviceLocal, name);
  }
  // Runs fn between a poison fill of `out` and the download.
  template <class T, class Fn>
  Image<T> run(const Buffer& out, int w, int h, Fn&& fn) {
    engine::Stream s(context());
    s.begin();
    s.fill(out, test::kPoison);
    s.barrier();
    fn(s);
    s.submit_and_wait();
    auto result = download_image<T>(context(), out, w, h);
    EXPECT_EQ(test::count_poison_in(result.pixels), 0u) << "elements left unwritten";
    return result;
  }
  Intrinsics intrinsics(int w, int h) {
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    return {300.0f + 300.0f * u(rng), 300.0f + 300.0f * u(rng), static_cast<float>(w) * (0.4f + 0.2f * u(rng)),
            static_cast<float>(h) * (0.4f + 0.2f * u(rng)), w, h};
  }
};

TEST_F(PreprocessGpu, DepthToMetresMatchesReference) {
  Image<std::uint16_t> raw(kW + 1, kH);  // odd width: the last word holds one pixel
  for (auto& v : raw.pixels) v = static_cast<std::uint16_t>(rng());
  params.depth_scale = 0.0002f;  // TUM-like scale, so the random values span min..max depth
  std::vector<std::uint32_t> packed(static_cast<std::size_t>(packed_depth_bytes(raw.size()) / 4), 0);
  std::memcpy(packed.data(), raw.pixels.data(), raw.size() * 2);
  Buffer in = device(packed.size() * 4, "raw");
  engine::upload<std::uint32_t>(context(), in, packed);
  Buffer out = device(raw.size() * 4, "metres");
  const auto push = make_push(params, {1, 1, 0, 0, raw.width, raw.height});
  const auto gpu = run<float>(out, raw.width, raw.height, [&](auto& s) { kernels.depth_to_metres(s, push, in, out); });
  EXPECT_TRUE(test::images_match(gpu, reference::depth_to_metres(raw, params), test::scalar_near(kDepth)));
}

// The half window and the way it is walked are compiled into the kernel: the objects' (the
// default window, 6, on sparse frames) and the scene's (3, SceneSlamConfig, dense), each way
// against the reference.
TEST_F(PreprocessGpu, BilateralMatchesReference) {
  const int scene = SceneSlamConfig{}.preprocess.radius;
  for (const auto& [radius, sparse] : {std::pair{params.radius, true}, std::pair{params.radius, false},
                                       std::pair{scene, false}, std::pair{scene, true}}) {
    SCOPED_TRACE(fmt::format("radius {}, sparse {}", radius, sparse));
    PreprocessParams with = params;
    with.radius = radius;
    with.sparse = sparse;
    const PreprocessKernels compiled(context(), with);
    // Valid only inside a random box, as an object's masked frames are: runs with no valid
    // centre next to runs with some.
    auto depth = test::random_depth_m(rng, kW, kH);
    std::uniform_int_distribution<int> ux(0, kW / 2), uy(0, kH / 2);
    const int x0 = ux(rng), y0 = uy(rng), x1 = x0 + kW / 3, y1 = y0 + kH / 3;
    for (int y = 0; y < kH; ++y) {
      for (int x = 0; x < kW; ++x) {
        if (x < x0 || x > x1 || y < y0 || y > y1) depth.at(x, y) = 0;
      }
    }
    Buffer in = device_from(depth, "depth");
    Buffer out = device(depth.size() * 4, "filtered");
    const auto push = make_push(with, {1, 1, 0, 0, kW, kH});
    const auto gpu = run<float>(out, kW, kH, [&](auto& s) { compiled.bilateral(s, push, in, out); });
    const auto cpu = reference::bilateral(depth, with);
    EXPECT_TRUE(test::images_match(gpu, cpu, test::scalar_near(kDepth)));
    // It is a smoother, not a copy: the output differs from the input where the input is valid.
    std::size_t valid = 0, changed = 0;
    for (std::size_t i = 0; i < depth.size(); ++i) {
      valid += depth.pixels[i] > 0;
      changed += depth.pixels[i] > 0 && gpu.pixels[i] != depth.pixels[i];
    }
    EXPECT_GT(changed, valid / 2);
  }
}

TEST_F(PreprocessGpu, IntensityMatchesReference) {
  const auto rgba = test::random_rgba(rng, kW, kH);
  Buffer in = device_from(rgba, "rgba");
  Buffer out = device(rgba.size() * 4, "intensity");
  const auto push = make_push(params, {1, 1, 0, 0, kW, kH});
  const auto gpu = run<float>(out, kW, kH, [&](auto& s) { kernels.intensity(s, push, in, out); });
  EXPECT_TRUE(test::images_match(gpu, reference::intensity(rgba), test::scalar_near(kUnit)));
}

TEST_F(PreprocessGpu, PyramidDownMatchesReference) {
  reference::Level fine{test::random_depth_m(rng, kW, kH), Image<float>(kW, kH)};
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  for (auto& v : fine.intensity.pixels) v = u(rng);
  const auto cpu = reference::pyramid_down(fine, params);
  Buffer fd = device_from(fine.depth, "fine depth"), fi = device_from(fine.intensity, "fine intensity");
  Buffer cd = device(cpu.depth.size() * 4, "coarse depth"), ci = device(cpu.depth.size() * 4, "coarse intensity");
  const auto push = make_push(params, {1, 1, 0, 0, kW / 2, kH / 2}, kW, kH);
  Image<float> gpu_intensity;
  const auto gpu_depth = run<float>(cd, kW / 2, kH / 2, [&](auto& s) {
    s.fill(ci, test::kPoison);
    s.barrier();
    kernels.pyramid_down(s, push, fd, fi, cd, ci);
  });
  gpu_intensity = download_image<float>(context(), ci, kW / 2, kH / 2);
  EXPECT_EQ(test::count_poison_in(gpu_intensity.pixels), 0u);
  EXPECT_TRUE(test::images_match(gpu_depth, cpu.depth, test::scalar_near(kDepth)));
  EXPECT_TRUE(test::images_match(gpu_intensity, cpu.intensity, test::scalar_near(kUnit)));
}

TEST_F(PreprocessGpu, VertexMapMatchesReference) {
  const auto depth = test::random_depth_m(rng, kW, kH);
  const auto k = intrinsics(kW, kH);
  Buffer in = device_from(depth, "depth");
  Buffer out = device(depth.size() * 16, "vertex");
  const auto push = make_push(params, k);
  const auto gpu = run<glm::vec4>(out, kW, kH, [&](auto& s) { kernels.vertex_map(s, push, in, out); });
  EXPECT_TRUE(test::images_match(gpu, reference::vertex_map(depth, k), test::vec4_near(kDepth)));
}

TEST_F(PreprocessGpu, NormalMapMatchesReference) {
  const auto k = intrinsics(kW, kH);
  // The GPU pass rebuilds the vertices from depth; the reference takes the vertex map of it.
  const auto depth = test::random_depth_m(rng, kW, kH);
  const auto vertex = reference::vertex_map(depth, k);
  Buffer in = device_from(depth, "depth");
  Buffer out = device(vertex.size() * 16, "normal");
  const auto push = make_push(params, k);
  const auto gpu = run<glm::vec4>(out, kW, kH, [&](auto& s) { kernels.normal_map(s, push, in, out); });
  const auto cpu = reference::normal_map(vertex, params);
  std::size_t bad = 0, valid = 0;
  for (std::size_t i = 0; i < cpu.size(); ++i) {
    valid += cpu.pixels[i].w > 0;
    bad += !normals_near(gpu.pixels[i], cpu.pixels[i], vertex.pixels[i]);
  }
  EXPECT_EQ(bad, 0u);
  EXPECT_GT(valid, cpu.size() / 2) << "the random scene should be mostly smooth";
  for (std::size_t i = 0; i < cpu.size(); ++i) {
    if (gpu.pixels[i].w > 0) {
      ASSERT_NEAR(glm::length(glm::vec3(gpu.pixels[i])), 1.0f, 1e-5f);
    }
  }
}

// The whole stage (Preprocessor: upload, all kernels, all levels) against reference::preprocess.
// Levels below 0 take the GPU's and the CPU's bilateral outputs, which differ by float rounding,
// through the pyramid's depth-jump test, so a pixel right at the threshold may fall either way:
// those few flips (<= 0.05 %) are allowed there.
void expect_stage_matches(engine::Context& context, const Image<std::uint16_t>& depth,
                          const Image<std::uint32_t>& rgba, const Intrinsics& k) {
  const PreprocessParams params;
  Preprocessor pre(context, k, params);
  pre.upload(depth, rgba);
  engine::Stream s(context);
  s.begin();
  pre.record(s);
  s.submit_and_wait();
  const auto gpu = read_back(context, pre);
  const auto cpu = reference::preprocess(depth, rgba, k, params);
  EXPECT_TRUE(test::images_match(gpu.raw_metres, cpu.raw_metres, test::scalar_near(kDepth)));
  ASSERT_EQ(gpu.levels.size(), cpu.levels.size());
  for (std::size_t l = 0; l < cpu.levels.size(); ++l) {
    SCOPED_TRACE("level " + std::to_string(l));
    const double flips = l == 0 ? 0.0 : 5e-4;
    const auto& g = gpu.levels[l];
    const auto& c = cpu.levels[l];
    EXPECT_TRUE(test::images_match(g.depth, c.depth, test::scalar_near(kDepth), flips));
    EXPECT_TRUE(test::images_match(g.intensity, c.intensity, test::scalar_near(kUnit)));
    EXPECT_TRUE(test::images_match(g.vertex, c.vertex, test::vec4_near(kDepth), flips));
    // Normals of real data are noisier: compare them at a looser 1e-3 and allow the flips.
    EXPECT_TRUE(test::images_match(g.normal, c.normal, test::vec4_near({1e-3f, 0.0f}), 1e-3));
  }
}

TEST_F(PreprocessGpu, WholeStageMatchesReferenceOnRandomFrames) {
  const auto k = intrinsics(kW * 2, kH * 2);
  expect_stage_matches(context(), test::random_depth_mm(rng, k.width, k.height),
                       test::random_rgba(rng, k.width, k.height), k);
}

TEST_F(PreprocessGpu, WholeStageMatchesReferenceOnRealKinectFrames) {
  SLAMM_REQUIRE_REDKITCHEN(dir);
  const io::FrameFolder folder(dir);
  ASSERT_EQ(folder.intrinsics().width, 640);
  for (const std::size_t i : {std::size_t{0}, folder.size() / 2, folder.size() - 1}) {
    SCOPED_TRACE("frame " + folder.id(i));
    const auto frame = folder.load(i);
    expect_stage_matches(context(), frame.depth, frame.rgba, folder.intrinsics());
  }
}

TEST_F(PreprocessGpu, RealFrameNormalsFaceTheCamera) {
  SLAMM_REQUIRE_REDKITCHEN(dir);
  const io::FrameFolder folder(dir);
  const auto frame = folder.load(0);
  Preprocessor pre(context(), folder.intrinsics());
  pre.upload(frame.depth, frame.rgba);
  engine::Stream s(context());
  s.begin();
  pre.record(s);
  s.submit_and_wait();
  const auto out = read_back(context(), pre);
  const auto& l0 = out.levels[0];
  std::size_t valid = 0;
  for (std::size_t i = 0; i < l0.normal.size(); ++i) {
    if (l0.normal.pixels[i].w == 0) continue;
    ++valid;
    ASSERT_LE(glm::dot(glm::vec3(l0.normal.pixels[i]), glm::vec3(l0.vertex.pixels[i])), 0.0f);
  }
  // A kitchen counter seen by a Kinect: most pixels have depth and a normal.
  EXPECT_GT(valid, l0.normal.size() * 7 / 10);
}

}  // namespace
}  // namespace slamm
