#include "tests/support/seed.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

namespace slamm::test {

std::uint32_t fresh_seed() {
  std::uint32_t seed = 0;
  if (const char* fixed = std::getenv("SLAMM_TEST_SEED")) {
    seed = static_cast<std::uint32_t>(std::stoul(fixed));
  } else {
    seed = std::random_device{}();
  }
  ::testing::Test::RecordProperty("seed", std::to_string(seed));
  std::printf("[ seed     ] SLAMM_TEST_SEED=%u\n", seed);
  return seed;
}

}  // namespace slamm::test
