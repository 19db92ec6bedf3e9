// Where the real data lives (../shared/data beside the checkout; read in place, never copied).
#pragma once

#include <filesystem>

namespace slamm::test {

// The 7-Scenes redkitchen frames. When they are absent the calling test is skipped, except in
// CI (CI=true), where a missing data set is a failure.
std::filesystem::path redkitchen_or_skip();
bool data_available();

}  // namespace slamm::test

#define SLAMM_REQUIRE_REDKITCHEN(var)                                              \
  const auto var = ::slamm::test::redkitchen_or_skip();                            \
  if (var.empty()) GTEST_SKIP() << "../shared/data/7scenes-redkitchen not present"
