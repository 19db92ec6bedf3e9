// Fresh random inputs for the robot tests, which link no host code (tests/support/random.h
// pulls in host's image types). Same contract: a new seed per test from std::random_device,
// printed and recorded, and SLAMM_TEST_SEED=<n> replays one.
#pragma once

#include <cstdint>

namespace slamm::test {

std::uint32_t robot_test_seed();

}  // namespace slamm::test
