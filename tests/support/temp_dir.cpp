#include "tests/support/temp_dir.h"

#include <fstream>
#include <random>
#include <stdexcept>
#include <string>

namespace slamm::test {

TempDir::TempDir() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() / ("slamm-test-" + std::to_string(rd()) + std::to_string(rd()));
  if (!std::filesystem::create_directories(path_)) throw std::runtime_error("cannot create " + path_.string());
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::filesystem::path TempDir::write(std::string_view name, std::string_view content) const {
  const auto p = path_ / name;
  std::ofstream out(p, std::ios::binary);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  return p;
}

}  // namespace slamm::test
