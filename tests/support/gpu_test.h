// The fixture of every GPU test: one engine::Context per test program (created on first use,
// with validation as SLAMM_VALIDATION says; CTest sets it to "require"), and a check after
// each test that the Khronos validation layer reported nothing.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <vector>

#include "engine/buffer.h"
#include "engine/context.h"
#include "host/core/gpu_image.h"
#include "host/core/image.h"

namespace slamm::test {

engine::Context& shared_context();

class GpuTest : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  engine::Context& context() { return shared_context(); }
  // A device-local buffer holding `image`.
  template <class T>
  engine::Buffer device_from(const Image<T>& image, const char* name) {
    engine::Buffer b(context(), image.size() * sizeof(T), engine::MemoryIntent::DeviceLocal, name);
    upload_image(context(), b, image);
    return b;
  }

 private:
  std::size_t errors_before_ = 0;
};

// A bit pattern no kernel writes (a NaN with a recognisable payload): filled into outputs
// before a dispatch so that any element the kernel forgot to write is caught.
inline constexpr std::uint32_t kPoison = 0x7fbadbadu;

// Counts the 32-bit words of `words` equal to kPoison.
std::size_t count_poison(std::span<const std::uint32_t> words);

template <class T>
std::size_t count_poison_in(const std::vector<T>& values) {
  static_assert(sizeof(T) % 4 == 0);
  return count_poison({reinterpret_cast<const std::uint32_t*>(values.data()), values.size() * sizeof(T) / 4});
}

}  // namespace slamm::test
