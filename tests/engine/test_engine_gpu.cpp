// The engine on a real Vulkan device (lavapipe here): buffers, kernels, streams, timelines,
// timestamps, images and the validation hook, each against a plain CPU expectation.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "engine/buffer.h"
#include "engine/error.h"
#include "engine/image.h"
#include "engine/kernel.h"
#include "engine/stream.h"
#include "engine/texel_view.h"
#include "engine/transfer.h"
#include "engine_test_push.h"
#include "slamm_shaders/registry.h"
#include "tests/support/gpu_test.h"
#include "tests/support/random.h"

namespace slamm::engine {
namespace {

using test::GpuTest;

std::vector<float> random_floats(std::size_t n) {
  std::mt19937 rng(test::fresh_seed());
  std::uniform_real_distribution<float> u(-100.0f, 100.0f);
  std::vector<float> v(n);
  for (auto& x : v) x = u(rng);
  return v;
}

Kernel affine_kernel(Context& c, float offset, std::uint32_t local = 64) {
  return Kernel(c, {&shaders::test_affine,
                    {BindingType::StorageBuffer, BindingType::StorageBuffer},
                    sizeof(gpu::AffinePush),
                    {local, 1, 1},
                    {SpecConstant::f32(3, offset)}});
}

class EngineGpu : public GpuTest {};

TEST_F(EngineGpu, ContextReportsTheDeviceLimits) {
  const auto& info = context().info();
  EXPECT_FALSE(info.name.empty());
  EXPECT_GT(info.max_storage_buffer_range, 0u);
  EXPECT_GT(info.max_workgroup_count[0], 0u);
  EXPECT_GT(info.subgroup_size, 0u);
  EXPECT_FALSE(info.heaps.empty());
}

TEST_F(EngineGpu, BufferRoundTripThroughDeviceLocalMemory) {
  const auto values = random_floats(100'003);
  Buffer device(context(), values.size() * 4, MemoryIntent::DeviceLocal, "round trip");
  upload<float>(context(), device, values);
  EXPECT_EQ(download<float>(context(), device, values.size()), values);
}

TEST_F(EngineGpu, DeviceLocalBufferHasNoHostMapping) {
  Buffer device(context(), 64, MemoryIntent::DeviceLocal, "device");
  EXPECT_THROW(device.mapped(), Error);
  Buffer upload_buffer(context(), 64, MemoryIntent::Upload, "upload");
  EXPECT_EQ(upload_buffer.mapped().size(), 64u);
  EXPECT_THROW(Buffer(context(), 0, MemoryIntent::DeviceLocal, "empty"), Error);
}

TEST_F(EngineGpu, KernelUsesPushAndSpecializationConstants) {
  const auto in = random_floats(100'003);
  const float scale = 1.75f, offset = -0.5f;
  Buffer a(context(), in.size() * 4, MemoryIntent::DeviceLocal, "in");
  Buffer b(context(), in.size() * 4, MemoryIntent::DeviceLocal, "out");
  upload<float>(context(), a, in);
  const auto kernel = affine_kernel(context(), offset, 128);
  Stream s(context());
  s.begin();
  s.fill(b, test::kPoison);
  s.barrier();
  const gpu::AffinePush push{scale, static_cast<gpu::uint>(in.size())};
  s.dispatch(kernel, {a, b}, push, groups_for_count(in.size(), 128));
  s.submit_and_wait();
  const auto out = download<float>(context(), b, in.size());
  EXPECT_EQ(test::count_poison_in(out), 0u);
  for (std::size_t i = 0; i < in.size(); ++i) {
    ASSERT_FLOAT_EQ(out[i], scale * in[i] + offset) << "at " << i;
  }
}

TEST_F(EngineGpu, GridsSpillingIntoYCoverEveryElement) {
  // A 100-group x limit forces the 2-D spill path that large buffers take at 65535 groups.
  const auto in = random_floats(64 * 100 * 3 + 17);
  Buffer a(context(), in.size() * 4, MemoryIntent::DeviceLocal, "in");
  Buffer b(context(), in.size() * 4, MemoryIntent::DeviceLocal, "out");
  upload<float>(context(), a, in);
  const auto kernel = affine_kernel(context(), 0.0f);
  Stream s(context());
  s.begin();
  s.fill(b, test::kPoison);
  s.barrier();
  const auto groups = groups_for_count(in.size(), 64, 100);
  EXPECT_EQ(groups[0], 100u);
  EXPECT_EQ(groups[1], 4u);
  s.dispatch(kernel, {a, b}, gpu::AffinePush{2.0f, static_cast<gpu::uint>(in.size())}, groups);
  s.submit_and_wait();
  const auto out = download<float>(context(), b, in.size());
  EXPECT_EQ(test::count_poison_in(out), 0u);
  for (std::size_t i = 0; i < in.size(); ++i) ASSERT_FLOAT_EQ(out[i], 2.0f * in[i]) << i;
}

TEST_F(EngineGpu, DispatchRejectsWrongArgumentsBeforeRecording) {
  Buffer a(context(), 256, MemoryIntent::DeviceLocal, "a");
  const auto kernel = affine_kernel(context(), 0.0f);
  Stream s(context());
  s.begin();
  EXPECT_THROW(s.dispatch(kernel, {a}, gpu::AffinePush{}, Groups{1, 1, 1}), Error);
  EXPECT_THROW(s.dispatch(kernel, {a, a}, std::uint32_t{0}, Groups{1, 1, 1}), Error);
  EXPECT_THROW(s.dispatch(kernel, {a, a}, gpu::AffinePush{}, Groups{0, 1, 1}), UnsupportedError);
  s.submit_and_wait();
}

TEST_F(EngineGpu, BindingBeyondMaxStorageBufferRangeIsAClearError) {
  const auto range = context().info().max_storage_buffer_range;
  if (range > (1ull << 30)) GTEST_SKIP() << "device binds up to " << (range >> 20) << " MiB";
  Buffer big(context(), range + 4, MemoryIntent::DeviceLocal, "big");
  const auto kernel = affine_kernel(context(), 0.0f);
  Stream s(context());
  s.begin();
  try {
    s.dispatch(kernel, {big, big}, gpu::AffinePush{}, Groups{1, 1, 1});
    FAIL() << "expected UnsupportedError";
  } catch (const UnsupportedError& e) {
    EXPECT_NE(std::string(e.what()).find("device address"), std::string::npos) << e.what();
  }
  // A sub-range of it is fine.
  EXPECT_NO_THROW(s.dispatch(kernel, {Arg(big, 0, 1024), Arg(big, 1024, 1024)},
                             gpu::AffinePush{1.0f, 16}, Groups{1, 1, 1}));
  s.submit_and_wait();
}

TEST_F(EngineGpu, TexelViewsReadTheBuffersWordsFromTheirFirstTexel) {
  const auto in = random_floats(100'003);
  Buffer a(context(), in.size() * 4, MemoryIntent::DeviceLocal, "in");
  Buffer b(context(), in.size() * 4, MemoryIntent::DeviceLocal, "out");
  upload<float>(context(), a, in);
  // The first texel at the smallest offset the device allows past 0.
  const auto first = std::max<VkDeviceSize>(1, context().info().min_texel_buffer_offset_alignment / 4);
  const std::size_t count = in.size() - first;
  const TexelView& view = a.texels(VK_FORMAT_R32_SFLOAT, first);
  EXPECT_EQ(view.count(), count);
  EXPECT_EQ(&a.texels(VK_FORMAT_R32_SFLOAT, first), &view) << "the buffer keeps one view per request";
  const Kernel kernel(context(), {&shaders::test_texel_affine,
                                  {BindingType::StorageTexelBuffer, BindingType::StorageBuffer},
                                  sizeof(gpu::AffinePush), {64, 1, 1}, {SpecConstant::f32(3, 0.25f)}});
  Stream s(context());
  s.begin();
  s.fill(b, test::kPoison);
  s.barrier();
  s.dispatch(kernel, {view, b}, gpu::AffinePush{-3.0f, static_cast<gpu::uint>(count)},
             groups_for_count(count, 64));
  s.submit_and_wait();
  const auto out = download<float>(context(), b, count);
  for (std::size_t i = 0; i < count; ++i) ASSERT_FLOAT_EQ(out[i], -3.0f * in[first + i] + 0.25f) << i;
  // A buffer where the kernel wants a texel view, or the reverse, is refused before recording.
  s.begin();
  EXPECT_THROW(s.dispatch(kernel, {a, b}, gpu::AffinePush{}, Groups{1, 1, 1}), Error);
  EXPECT_THROW(s.dispatch(kernel, {view, view}, gpu::AffinePush{}, Groups{1, 1, 1}), Error);
  s.submit_and_wait();
}

TEST_F(EngineGpu, TexelViewsOutsideTheBufferOrTheDevicesLimitsAreClearErrors) {
  Buffer a(context(), 4096, MemoryIntent::DeviceLocal, "words");
  EXPECT_THROW(TexelView(context(), a, VK_FORMAT_R32_UINT, 1000, 100), Error);
  EXPECT_THROW(TexelView(context(), a, VK_FORMAT_R32_UINT, 0, 0), UnsupportedError);
  EXPECT_THROW(TexelView(context(), a, VK_FORMAT_R8G8B8A8_UNORM, 0, 16), UnsupportedError);
  const auto limit = context().info().max_texel_buffer_elements;
  try {
    TexelView(context(), a, VK_FORMAT_R32_UINT, 0, limit + 1);
    FAIL() << "expected UnsupportedError";
  } catch (const UnsupportedError& e) {
    EXPECT_NE(std::string(e.what()).find("maxTexelBufferElements"), std::string::npos) << e.what();
  }
  if (context().info().min_texel_buffer_offset_alignment > 4) {
    EXPECT_THROW(a.texels(VK_FORMAT_R32_UINT, 1), Error);
  }
}

TEST_F(EngineGpu, StorageImagesRoundTripThroughAKernel) {
  const std::uint32_t w = 37, h = 23;
  const auto in = random_floats(w * h);
  Buffer staging(context(), in.size() * 4, MemoryIntent::DeviceLocal, "texels");
  upload<float>(context(), staging, in);
  Image src(context(), w, h, VK_FORMAT_R32_SFLOAT, "src");
  Image dst(context(), w, h, VK_FORMAT_R32_SFLOAT, "dst");
  const Kernel kernel(context(), {&shaders::test_image_scale,
                                  {BindingType::StorageImage, BindingType::StorageImage}, 0, {8, 8, 1}, {}});
  Buffer out(context(), in.size() * 4, MemoryIntent::DeviceLocal, "out");
  Stream s(context());
  s.begin();
  s.prepare(src);
  s.prepare(dst);
  s.copy(staging, src);
  s.barrier();
  s.dispatch(kernel, {src, dst}, nullptr, 0, Groups{(w + 7) / 8, (h + 7) / 8, 1});
  s.barrier();
  s.copy(dst, out);
  s.submit_and_wait();
  const auto result = download<float>(context(), out, in.size());
  for (std::size_t i = 0; i < in.size(); ++i) ASSERT_FLOAT_EQ(result[i], 2.0f * in[i]) << i;
}

TEST_F(EngineGpu, TimelineOrdersTwoStreams) {
  Buffer data(context(), 4096, MemoryIntent::DeviceLocal, "data");
  Buffer readback(context(), 4096, MemoryIntent::Readback, "readback");
  Stream producer(context()), consumer(context());
  producer.begin();
  producer.fill(data, 0x12345678u);
  const std::uint64_t done = producer.submit();
  consumer.begin();
  consumer.copy(data, readback);
  consumer.wait_for(producer.timeline(), done);
  consumer.submit_and_wait();
  EXPECT_GE(producer.timeline().value(), done);
  const auto words = readback.mapped_as<std::uint32_t>();
  EXPECT_TRUE(std::all_of(words.begin(), words.end(), [](auto w) { return w == 0x12345678u; }));
  // The stream can be reused: begin() waits for its previous submission.
  producer.begin();
  producer.fill(data, 7u);
  producer.submit_and_wait();
  EXPECT_EQ(producer.last_submitted(), 2u);
}

TEST_F(EngineGpu, TimestampsMeasureEachNamedScope) {
  const auto in = random_floats(1 << 20);
  Buffer a(context(), in.size() * 4, MemoryIntent::DeviceLocal, "in");
  Buffer b(context(), in.size() * 4, MemoryIntent::DeviceLocal, "out");
  upload<float>(context(), a, in);
  const auto kernel = affine_kernel(context(), 1.0f);
  Stream s(context());
  s.begin();
  s.time("first", [&] {
    s.dispatch(kernel, {a, b}, gpu::AffinePush{1.0f, static_cast<gpu::uint>(in.size())}, groups_for_count(in.size(), 64));
  });
  s.barrier();
  s.time("second", [&] {
    s.dispatch(kernel, {b, a}, gpu::AffinePush{1.0f, static_cast<gpu::uint>(in.size())}, groups_for_count(in.size(), 64));
  });
  s.submit_and_wait();
  const auto& t = s.timings();
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].name, "first");
  EXPECT_EQ(t[1].name, "second");
  EXPECT_GT(t[0].ms, 0.0);
  EXPECT_GT(t[1].ms, 0.0);
  EXPECT_LT(t[0].ms, 10'000.0);
}

TEST_F(EngineGpu, StreamMisuseIsReported) {
  Stream s(context());
  Buffer a(context(), 16, MemoryIntent::DeviceLocal, "a");
  EXPECT_THROW(s.fill(a, 0), Error);  // not recording
  s.begin();
  EXPECT_THROW(s.begin(), Error);
  s.begin_timing("open");
  EXPECT_THROW(s.submit(), Error);
  s.end_timing();
  s.submit_and_wait();
}

TEST(ValidationHook, InvalidUsageBecomesAValidationError) {
  Context context({ValidationMode::Required, std::nullopt});
  ASSERT_TRUE(context.validation_active());
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 0;  // VUID-VkBufferCreateInfo-size-00912
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  vkCreateBuffer(context.device(), &info, nullptr, &buffer);
  try {
    context.throw_if_validation_errors();
    FAIL() << "the validation layer did not report a zero-sized buffer";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("size"), std::string::npos) << e.what();
  }
  if (buffer != VK_NULL_HANDLE) vkDestroyBuffer(context.device(), buffer, nullptr);
}

TEST(DeviceSelection, SelectorPicksOrFailsWithTheList) {
  const auto devices = list_devices();
  ASSERT_FALSE(devices.empty());
  const Context by_index({std::nullopt, std::string("0")});
  EXPECT_EQ(by_index.info().name, devices[0].name);
  try {
    const Context none({std::nullopt, std::string("no-such-device-xyz")});
    FAIL();
  } catch (const NoDeviceError& e) {
    EXPECT_NE(std::string(e.what()).find(devices[0].name), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace slamm::engine
