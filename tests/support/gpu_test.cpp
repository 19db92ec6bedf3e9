#include "tests/support/gpu_test.h"

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>

#include "engine/error.h"

namespace slamm::test {

engine::Context& shared_context() {
  static const std::unique_ptr<engine::Context> context = std::make_unique<engine::Context>();
  return *context;
}

void GpuTest::SetUp() {
  // Errors left from an earlier test must not be blamed on this one (that test already failed).
  try {
    context().throw_if_validation_errors();
  } catch (const engine::ValidationError&) {
  }
  errors_before_ = context().validation_error_count();
}

void GpuTest::TearDown() {
  EXPECT_EQ(context().validation_error_count(), errors_before_)
      << "the Vulkan validation layer reported errors during this test";
  if (std::getenv("SLAMM_VALIDATION") && std::string(std::getenv("SLAMM_VALIDATION")) == "require") {
    EXPECT_TRUE(context().validation_active()) << "validation was required but is not active";
  }
}

std::size_t count_poison(std::span<const std::uint32_t> words) {
  return static_cast<std::size_t>(std::count(words.begin(), words.end(), kPoison));
}

}  // namespace slamm::test
