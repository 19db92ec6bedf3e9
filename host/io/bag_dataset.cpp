#include "host/io/bag_dataset.h"

#include <fmt/format.h>

#include "host/core/input_error.h"

namespace slamm::io {

BagDataset::BagDataset(const std::filesystem::path& bag, const ros1::RgbdTopics& topics) : path_(bag) {
  try {
    reader_ = std::make_unique<ros1::RgbdBagReader>(bag, topics);
    // The intrinsics are the first frame's CameraInfo (a camera's do not change).
    const ros1::RgbdFrameData f = reader_->load(0);
    intrinsics_ = {static_cast<float>(f.fx), static_cast<float>(f.fy), static_cast<float>(f.cx),
                   static_cast<float>(f.cy), f.width, f.height};
  } catch (const ros1::RgbdBagError& e) {
    throw InputError(bag, e.problem());
  }
}

RgbdFrame BagDataset::load(std::size_t i) const {
  ros1::RgbdFrameData f;
  try {
    f = reader_->load(i);
  } catch (const ros1::RgbdBagError& e) {
    throw InputError(path_, e.problem());
  }
  RgbdFrame frame;
  frame.id = fmt::format("{:06d}", i);
  frame.timestamp = f.stamp;
  frame.depth.width = frame.rgba.width = f.width;
  frame.depth.height = frame.rgba.height = f.height;
  frame.depth.pixels = std::move(f.depth_mm);
  frame.rgba.pixels = std::move(f.rgba);
  const std::string where = fmt::format("{} (frame {})", path_.string(), i);
  check_frame_images(frame, intrinsics_, where, where);
  return frame;
}

}  // namespace slamm::io
