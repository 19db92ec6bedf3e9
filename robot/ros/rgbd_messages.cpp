#include "robot/ros/rgbd_messages.h"

#include <fmt/format.h>
#include <sensor_msgs/image_encodings.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace slamm::ros1 {
namespace {

namespace enc = sensor_msgs::image_encodings;

// Rows of `bytes_per_pixel`-byte pixels, `step` bytes apart, must fit the data.
void check_layout(const sensor_msgs::Image& m, std::size_t bytes_per_pixel, const std::string& topic) {
  if (m.width == 0 || m.height == 0) throw RgbdTopicError(topic, "an empty image");
  if (m.step < m.width * bytes_per_pixel)
    throw RgbdTopicError(topic, fmt::format("step {} is shorter than a row of {} {} pixels", m.step, m.width, m.encoding));
  if (m.data.size() < static_cast<std::size_t>(m.step) * m.height)
    throw RgbdTopicError(topic, fmt::format("{} bytes for {} rows of {}", m.data.size(), m.height, m.step));
}

bool host_is_big_endian() {
  const std::uint16_t one = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  return first == 0;
}

}  // namespace

std::vector<std::uint32_t> decode_colour(const sensor_msgs::Image& m, const std::string& topic) {
  struct Layout {
    const std::string& encoding;
    std::size_t r, g, b, bpp;
  };
  const Layout layouts[] = {{enc::RGB8, 0, 1, 2, 3}, {enc::BGR8, 2, 1, 0, 3}, {enc::RGBA8, 0, 1, 2, 4}, {enc::BGRA8, 2, 1, 0, 4}};
  const Layout* layout = nullptr;
  for (const Layout& l : layouts)
    if (l.encoding == m.encoding) layout = &l;
  if (!layout) throw RgbdTopicError(topic, "colour encoding '" + m.encoding + "' is not rgb8, bgr8, rgba8 or bgra8");
  const auto [enc_name, r, g, b, bpp] = *layout;
  check_layout(m, bpp, topic);
  std::vector<std::uint32_t> out(static_cast<std::size_t>(m.width) * m.height);
  for (std::uint32_t y = 0; y < m.height; ++y) {
    const std::uint8_t* row = m.data.data() + static_cast<std::size_t>(y) * m.step;
    for (std::uint32_t x = 0; x < m.width; ++x) {
      const std::uint8_t* p = row + x * bpp;
      out[static_cast<std::size_t>(y) * m.width + x] =
          std::uint32_t{p[r]} | (std::uint32_t{p[g]} << 8) | (std::uint32_t{p[b]} << 16) | 0xFF000000u;
    }
  }
  return out;
}

std::vector<std::uint16_t> decode_depth_mm(const sensor_msgs::Image& m, const std::string& topic) {
  const bool mm = m.encoding == enc::TYPE_16UC1 || m.encoding == enc::MONO16;
  const bool metres = m.encoding == enc::TYPE_32FC1;
  if (!mm && !metres)
    throw RgbdTopicError(topic, "depth encoding '" + m.encoding + "' is not 16UC1 (mm) or 32FC1 (m)");
  const std::size_t bpp = mm ? 2 : 4;
  check_layout(m, bpp, topic);
  const bool swap = (m.is_bigendian != 0) != host_is_big_endian();
  std::vector<std::uint16_t> out(static_cast<std::size_t>(m.width) * m.height);
  for (std::uint32_t y = 0; y < m.height; ++y) {
    const std::uint8_t* row = m.data.data() + static_cast<std::size_t>(y) * m.step;
    for (std::uint32_t x = 0; x < m.width; ++x) {
      std::uint8_t bytes[4];
      std::memcpy(bytes, row + x * bpp, bpp);
      if (swap) std::reverse(bytes, bytes + bpp);
      std::uint16_t v = 0;
      if (mm) {
        std::memcpy(&v, bytes, 2);
      } else {
        float metres_value = 0;
        std::memcpy(&metres_value, bytes, 4);
        // NaN and non-positive mean no reading (the 32FC1 convention); beyond 65.535 m too.
        const double d = std::round(static_cast<double>(metres_value) * 1000.0);
        v = std::isfinite(d) && d > 0 && d <= 65535 ? static_cast<std::uint16_t>(d) : 0;
      }
      out[static_cast<std::size_t>(y) * m.width + x] = v;
    }
  }
  return out;
}

void decode_camera_info(const sensor_msgs::CameraInfo& m, const std::string& topic, RgbdFrameData& f) {
  if (m.width != static_cast<std::uint32_t>(f.width) || m.height != static_cast<std::uint32_t>(f.height))
    throw RgbdTopicError(topic, fmt::format("CameraInfo is {}x{} but the images are {}x{}", m.width,
                                            m.height, f.width, f.height));
  const auto& K = m.K;
  if (!(K[0] > 0) || !(K[4] > 0) || K[1] != 0 || K[3] != 0 || K[6] != 0 || K[7] != 0 || K[8] != 1)
    throw RgbdTopicError(topic, "K is not a pinhole camera matrix (fx 0 cx; 0 fy cy; 0 0 1)");
  f.fx = K[0];
  f.fy = K[4];
  f.cx = K[2];
  f.cy = K[5];
}

sensor_msgs::Image encode_colour(const RgbdFrameView& f, const std_msgs::Header& header) {
  const auto w = static_cast<std::size_t>(f.width), h = static_cast<std::size_t>(f.height);
  sensor_msgs::Image rgb;
  rgb.header = header;
  rgb.width = static_cast<std::uint32_t>(w);
  rgb.height = static_cast<std::uint32_t>(h);
  rgb.encoding = enc::RGB8;
  rgb.step = static_cast<std::uint32_t>(3 * w);
  rgb.data.resize(3 * w * h);
  for (std::size_t i = 0; i < w * h; ++i) {
    const std::uint32_t p = f.rgba[i];
    rgb.data[3 * i + 0] = static_cast<std::uint8_t>(p & 0xFFu);
    rgb.data[3 * i + 1] = static_cast<std::uint8_t>((p >> 8) & 0xFFu);
    rgb.data[3 * i + 2] = static_cast<std::uint8_t>((p >> 16) & 0xFFu);
  }
  return rgb;
}

sensor_msgs::Image encode_depth(const RgbdFrameView& f, const std_msgs::Header& header) {
  const auto w = static_cast<std::size_t>(f.width), h = static_cast<std::size_t>(f.height);
  sensor_msgs::Image depth;
  depth.header = header;
  depth.width = static_cast<std::uint32_t>(w);
  depth.height = static_cast<std::uint32_t>(h);
  depth.encoding = enc::TYPE_16UC1;
  depth.is_bigendian = host_is_big_endian() ? 1 : 0;
  depth.step = static_cast<std::uint32_t>(2 * w);
  depth.data.resize(2 * w * h);
  std::memcpy(depth.data.data(), f.depth_mm, depth.data.size());
  return depth;
}

sensor_msgs::CameraInfo encode_camera_info(const RgbdFrameView& f, const std_msgs::Header& header) {
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = static_cast<std::uint32_t>(f.width);
  info.height = static_cast<std::uint32_t>(f.height);
  info.distortion_model = "plumb_bob";
  info.D = {0, 0, 0, 0, 0};
  info.K = {f.fx, 0, f.cx, 0, f.fy, f.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {f.fx, 0, f.cx, 0, 0, f.fy, f.cy, 0, 0, 0, 1, 0};
  return info;
}

}  // namespace slamm::ros1
