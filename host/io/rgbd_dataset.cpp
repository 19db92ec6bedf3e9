#include "host/io/rgbd_dataset.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <regex>

#include "host/core/input_error.h"
#include "host/io/frame_folder.h"
#include "host/io/tum_dataset.h"
#if SLAMM_WITH_ROS
#include "host/io/bag_dataset.h"
#endif

namespace slamm::io {
namespace {

bool is_frame_folder(const std::filesystem::path& folder) {
  const std::regex pattern(R"(frame-\d+\.depth\.png)");
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    if (std::regex_match(entry.path().filename().string(), pattern)) return true;
  }
  return false;
}

bool is_tum_folder(const std::filesystem::path& folder) {
  std::error_code ec;
  return std::filesystem::exists(folder / kTumRgbList, ec) && std::filesystem::exists(folder / kTumDepthList, ec);
}

bool is_bag_file(const std::filesystem::path& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && path.extension() == ".bag";
}

}  // namespace

const std::map<std::string, DatasetFormat>& dataset_format_names() {
  static const std::map<std::string, DatasetFormat> names{
      {"auto", DatasetFormat::Auto}, {"frames", DatasetFormat::Frames}, {"tum", DatasetFormat::Tum}, {"bag", DatasetFormat::Bag}};
  return names;
}

std::unique_ptr<RgbdDataset> open_dataset(const std::filesystem::path& folder, DatasetFormat format,
                                          std::optional<double> depth_scale, const ros1::RgbdTopics& topics) {
  if (format == DatasetFormat::Auto && is_bag_file(folder)) format = DatasetFormat::Bag;
  if (format == DatasetFormat::Bag) {
#if SLAMM_WITH_ROS
    if (depth_scale) throw InputError(folder, "a bag's depth is in millimetres (16UC1) or metres (32FC1): no --depth-scale");
    return std::make_unique<BagDataset>(folder, topics);
#else
    (void)topics;
    throw InputError(folder, "a rosbag, and this slamm was built without ROS (-DSLAMM_WITH_ROS=OFF)");
#endif
  }
  if (format == DatasetFormat::Auto) {
    std::error_code ec;
    if (!std::filesystem::is_directory(folder, ec)) throw InputError(folder, "not a folder (nor a .bag file)");
    if (is_tum_folder(folder)) {
      format = DatasetFormat::Tum;
    } else if (is_frame_folder(folder)) {
      format = DatasetFormat::Frames;
    } else {
      throw InputError(folder,
                       "neither a frame folder (frame-NNNNNN.depth.png) nor a TUM RGB-D folder (rgb.txt, depth.txt)");
    }
  }
  if (format == DatasetFormat::Tum) {
    return std::make_unique<TumDataset>(folder, depth_scale.value_or(kTumDepthScale));
  }
  return std::make_unique<FrameFolder>(folder, depth_scale.value_or(kFrameFolderDepthScale));
}

void check_frame_images(const RgbdFrame& frame, const Intrinsics& k, const std::filesystem::path& depth_path,
                        const std::filesystem::path& colour_path) {
  const auto check_size = [&](const std::filesystem::path& p, int w, int h) {
    if (w != k.width || h != k.height) {
      throw InputError(p, fmt::format("image is {}x{}, the data set's depth is {}x{}", w, h, k.width, k.height));
    }
  };
  check_size(depth_path, frame.depth.width, frame.depth.height);
  check_size(colour_path, frame.rgba.width, frame.rgba.height);
  if (std::all_of(frame.depth.pixels.begin(), frame.depth.pixels.end(), [](auto v) { return v == 0; })) {
    throw InputError(depth_path, "depth is all zero (no valid measurement)");
  }
}

double checked_depth_scale(const std::filesystem::path& folder, double scale) {
  if (!std::isfinite(scale) || scale <= 0) {
    throw InputError(folder, fmt::format("depth scale {} is not a positive number of metres per unit", scale));
  }
  return scale;
}

}  // namespace slamm::io
