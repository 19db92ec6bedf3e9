#include "host/io/image_io.h"

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <system_error>

#include "host/core/input_error.h"
#include "host/io/atomic_file.h"
#include "host/io/png_reader.h"

namespace slamm::io {

Image<std::uint16_t> read_depth_png(const std::filesystem::path& path) {
  return read_png_gray16(path);
}

Image<std::uint32_t> read_colour_image(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "file not found");
  if (has_png_signature(path) || path.extension() == ".png") return read_png_rgba8(path);
  // JPEG and the other formats OpenCV decodes.
  cv::Mat m;
  try {
    m = cv::imread(path.string(), cv::IMREAD_COLOR);  // always 8-bit BGR
  } catch (const cv::Exception& e) {
    throw InputError(path, fmt::format("unreadable image ({})", e.msg));
  }
  if (m.empty()) throw InputError(path, "unreadable or corrupt image");
  Image<std::uint32_t> out(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) {
    const auto* row = m.ptr<cv::Vec3b>(y);
    for (int x = 0; x < m.cols; ++x) {
      const cv::Vec3b bgr = row[x];
      out.at(x, y) = std::uint32_t{bgr[2]} | (std::uint32_t{bgr[1]} << 8) |
                     (std::uint32_t{bgr[0]} << 16) | 0xff000000u;
    }
  }
  return out;
}

void write_image_atomic(const std::filesystem::path& path, const cv::Mat& image) {
  write_atomic(path, [&](const std::filesystem::path& temporary) {
    bool ok = false;
    try {
      ok = cv::imwrite(temporary.string(), image);
    } catch (const cv::Exception& e) {
      throw InputError(path, fmt::format("cannot write image ({})", e.msg));
    }
    if (!ok) throw InputError(path, "cannot write image");
  });
}

cv::Mat3b bgr_from_rgba(const Image<std::uint32_t>& rgba) {
  cv::Mat3b bgr(rgba.height, rgba.width);
  for (int y = 0; y < rgba.height; ++y) {
    for (int x = 0; x < rgba.width; ++x) {
      const std::uint32_t c = rgba.at(x, y);
      bgr(y, x) = cv::Vec3b(static_cast<std::uint8_t>(c >> 16), static_cast<std::uint8_t>(c >> 8),
                            static_cast<std::uint8_t>(c));
    }
  }
  return bgr;
}

}  // namespace slamm::io
