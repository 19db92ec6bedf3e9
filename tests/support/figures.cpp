#include "tests/support/figures.h"

#include <cstdlib>
#include <filesystem>

#include "host/io/image_io.h"

namespace slamm::test {

void write_figure(const std::string& name, const cv::Mat& image) {
  const char* folder = std::getenv("SLAMM_TEST_FIGURES");
  if (folder == nullptr || *folder == '\0') return;
  std::filesystem::create_directories(folder);
  io::write_image_atomic(std::filesystem::path(folder) / name, image);
}

}  // namespace slamm::test
