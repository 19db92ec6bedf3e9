// The seed of every test that draws fresh random input: a new one per test from
// std::random_device, printed and recorded as a test property; SLAMM_TEST_SEED=<n> replays one.
// A library of its own (slamm_test_seed, no host code) so that robot/ tests share it.
#pragma once

#include <cstdint>

namespace slamm::test {

std::uint32_t fresh_seed();

}  // namespace slamm::test
