#include "host/io/frame_folder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <regex>

#include "host/core/input_error.h"
#include "host/io/image_io.h"

namespace slamm::io {
namespace {

constexpr const char* kIntrinsicsFile = "camera-intrinsics.txt";

}  // namespace

Intrinsics read_intrinsics(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "file not found or unreadable");
  std::vector<double> values;
  std::string token;
  while (in >> token) {
    try {
      std::size_t used = 0;
      values.push_back(std::stod(token, &used));
      if (used != token.size()) throw std::invalid_argument(token);
    } catch (const std::exception&) {
      throw InputError(path, fmt::format("'{}' is not a number", token));
    }
  }
  if (values.size() != 9) {
    throw InputError(path, fmt::format("expected a 3x3 matrix (9 numbers), found {}", values.size()));
  }
  for (double v : values) {
    if (!std::isfinite(v)) throw InputError(path, "matrix holds a non-finite value");
  }
  const bool shape = values[1] == 0 && values[3] == 0 && values[6] == 0 && values[7] == 0 &&
                     values[8] == 1;
  if (!shape || values[0] <= 0 || values[4] <= 0) {
    throw InputError(path, "not a pinhole K ([fx 0 cx; 0 fy cy; 0 0 1] with fx, fy > 0)");
  }
  Intrinsics k;
  k.fx = static_cast<float>(values[0]);
  k.fy = static_cast<float>(values[4]);
  k.cx = static_cast<float>(values[2]);
  k.cy = static_cast<float>(values[5]);
  return k;
}

FrameFolder::FrameFolder(const std::filesystem::path& folder) : folder_(folder) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) throw InputError(folder, "not a folder");
  const std::regex pattern(R"(frame-(\d+)\.depth\.png)");
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, pattern)) ids_.push_back(m[1]);
  }
  if (ec) throw InputError(folder, "cannot list the folder");
  if (ids_.empty()) throw InputError(folder, "no frame-NNNNNN.depth.png files (empty data set?)");
  std::sort(ids_.begin(), ids_.end());
  intrinsics_ = read_intrinsics(folder / kIntrinsicsFile);
  const auto first = read_depth_png(depth_path(0));
  intrinsics_.width = first.width;
  intrinsics_.height = first.height;
}

std::filesystem::path FrameFolder::depth_path(std::size_t i) const {
  return folder_ / fmt::format("frame-{}.depth.png", ids_.at(i));
}

std::filesystem::path FrameFolder::colour_path(std::size_t i) const {
  return folder_ / fmt::format("frame-{}.color.png", ids_.at(i));
}

RgbdFrame FrameFolder::load(std::size_t i) const {
  RgbdFrame frame{ids_.at(i), read_depth_png(depth_path(i)), read_colour_image(colour_path(i))};
  const auto check_size = [&](const std::filesystem::path& p, int w, int h) {
    if (w != intrinsics_.width || h != intrinsics_.height) {
      throw InputError(p, fmt::format("image is {}x{}, the data set's depth is {}x{}", w, h,
                                      intrinsics_.width, intrinsics_.height));
    }
  };
  check_size(depth_path(i), frame.depth.width, frame.depth.height);
  check_size(colour_path(i), frame.rgba.width, frame.rgba.height);
  if (std::all_of(frame.depth.pixels.begin(), frame.depth.pixels.end(), [](auto v) { return v == 0; })) {
    throw InputError(depth_path(i), "depth is all zero (no valid measurement)");
  }
  return frame;
}

}  // namespace slamm::io
