// A 1 GiB buffer - eight times lavapipe's 128 MiB maxStorageBufferRange - uploaded, rewritten
// by a kernel through its buffer device address, and read back word for word.
#include <gtest/gtest.h>

#include "engine/buffer.h"
#include "engine/kernel.h"
#include "engine/stream.h"
#include "engine/transfer.h"
#include "engine_test_push.h"
#include "slamm_shaders/registry.h"
#include "tests/support/gpu_test.h"
#include "tests/support/random.h"

namespace slamm::engine {
namespace {

class LargeBuffer : public test::GpuTest {};

TEST_F(LargeBuffer, OneGibRoundTripThroughDeviceAddress) {
  if (!context().info().buffer_device_address) GTEST_SKIP() << "no bufferDeviceAddress";
  constexpr std::uint64_t kBytes = 1ull << 30;
  constexpr std::uint64_t kWords = kBytes / 4;
  const std::uint32_t seed = test::fresh_seed();
  std::vector<std::uint32_t> words(kWords);
  for (std::uint64_t i = 0; i < kWords; ++i) words[i] = static_cast<std::uint32_t>(i * 2654435761u) ^ seed;

  Buffer big(context(), kBytes, MemoryIntent::DeviceLocal, "1 GiB");
  upload<std::uint32_t>(context(), big, words);
  const Kernel kernel(context(), {&shaders::test_address_rewrite, {}, sizeof(gpu::AddressPush), {256, 1, 1}, {}});
  const VkDeviceAddress address = big.device_address();
  ASSERT_NE(address, 0u);
  gpu::AddressPush push{};
  push.address = {static_cast<gpu::uint>(address & 0xffffffffu), static_cast<gpu::uint>(address >> 32)};
  push.count = static_cast<gpu::uint>(kWords);
  Stream s(context());
  s.begin();
  s.dispatch(kernel, {}, push, groups_for_count(kWords, 256));
  s.submit_and_wait();

  const auto result = download<std::uint32_t>(context(), big, kWords);
  std::uint64_t wrong = 0, first_wrong = kWords;
  for (std::uint64_t i = 0; i < kWords; ++i) {
    if (result[i] != words[i] * 3u + 1u) {
      if (wrong++ == 0) first_wrong = i;
    }
  }
  EXPECT_EQ(wrong, 0u) << "first wrong word at " << first_wrong;
}

}  // namespace
}  // namespace slamm::engine
