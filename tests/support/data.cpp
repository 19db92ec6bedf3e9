#include "tests/support/data.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace slamm::test {

bool data_available() {
  return std::filesystem::is_directory(std::filesystem::path(SLAMM_SHARED_DATA_DIR) / "7scenes-redkitchen");
}

std::filesystem::path redkitchen_or_skip() {
  const auto dir = std::filesystem::path(SLAMM_SHARED_DATA_DIR) / "7scenes-redkitchen";
  if (std::filesystem::is_directory(dir)) return dir;
  const char* ci = std::getenv("CI");
  if (ci && std::string(ci) == "true") {
    ADD_FAILURE() << "CI=true but the data set is missing: " << dir;
  }
  return {};
}

}  // namespace slamm::test
