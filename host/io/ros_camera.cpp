#include "host/io/ros_camera.h"

#include <fmt/format.h>

#include "host/core/input_error.h"

namespace slamm::io {

RosCamera::RosCamera(const ros1::RgbdTopics& topics, double first_frame_s) : subscriber_(topics) {
  std::optional<ros1::RgbdFrameData> f;
  try {
    f = subscriber_.next(first_frame_s);
  } catch (const ros1::RgbdTopicError& e) {
    throw InputError(e.topic(), e.problem());
  }
  if (!f) {
    throw InputError(topics.rgb, fmt::format("no frame (with {} and {}) within {:g} s", topics.depth, topics.info,
                                             first_frame_s));
  }
  intrinsics_ = {static_cast<float>(f->fx), static_cast<float>(f->fy), static_cast<float>(f->cx),
                 static_cast<float>(f->cy), f->width, f->height};
  first_ = to_frame(std::move(*f));
}

std::optional<RgbdFrame> RosCamera::next(double timeout_s) {
  if (first_) {
    std::optional<RgbdFrame> f = std::move(first_);
    first_.reset();
    return f;
  }
  std::optional<ros1::RgbdFrameData> f;
  try {
    f = subscriber_.next(timeout_s);
  } catch (const ros1::RgbdTopicError& e) {
    throw InputError(e.topic(), e.problem());
  }
  if (!f) return std::nullopt;
  return to_frame(std::move(*f));
}

RgbdFrame RosCamera::to_frame(ros1::RgbdFrameData&& f) {
  RgbdFrame frame;
  frame.id = fmt::format("{:06d}", count_++);
  frame.timestamp = f.stamp;
  frame.depth.width = frame.rgba.width = f.width;
  frame.depth.height = frame.rgba.height = f.height;
  frame.depth.pixels = std::move(f.depth_mm);
  frame.rgba.pixels = std::move(f.rgba);
  const std::filesystem::path depth = subscriber_.topics().depth, colour = subscriber_.topics().rgb;
  check_frame_images(frame, intrinsics_, depth, colour);
  return frame;
}

}  // namespace slamm::io
