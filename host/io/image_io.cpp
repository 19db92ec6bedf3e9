#include "host/io/image_io.h"

#include <fmt/format.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <system_error>

#include "host/core/input_error.h"

namespace slamm::io {
namespace {

std::string describe_type(const cv::Mat& m) {
  const int depth = m.depth();
  const char* bits = depth == CV_8U ? "8-bit" : depth == CV_16U ? "16-bit" : depth == CV_32F ? "float" : "other";
  return fmt::format("{} {}-channel", bits, m.channels());
}

cv::Mat read_any(const std::filesystem::path& path, int flags) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "file not found");
  cv::Mat image;
  try {
    image = cv::imread(path.string(), flags);
  } catch (const cv::Exception& e) {
    throw InputError(path, fmt::format("unreadable image ({})", e.msg));
  }
  if (image.empty()) throw InputError(path, "unreadable or corrupt image");
  return image;
}

}  // namespace

Image<std::uint16_t> read_depth_png(const std::filesystem::path& path) {
  const cv::Mat m = read_any(path, cv::IMREAD_UNCHANGED);
  if (m.type() != CV_16UC1) {
    throw InputError(path, fmt::format("depth must be a 16-bit single-channel image, got {}",
                                       describe_type(m)));
  }
  Image<std::uint16_t> out(m.cols, m.rows);
  for (int y = 0; y < m.rows; ++y) {
    const auto* row = m.ptr<std::uint16_t>(y);
    std::copy(row, row + m.cols, out.pixels.begin() + static_cast<std::ptrdiff_t>(out.index(0, y)));
  }
  return out;
}

Image<std::uint32_t> read_colour_image(const std::filesystem::path& path) {
  const cv::Mat m = read_any(path, cv::IMREAD_COLOR);  // always 8-bit BGR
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
  // Keep the extension last so OpenCV picks the right encoder for the temporary file.
  auto temporary = path;
  temporary.replace_filename(fmt::format(".{}.partial{}", path.stem().string(), path.extension().string()));
  bool ok = false;
  try {
    ok = cv::imwrite(temporary.string(), image);
  } catch (const cv::Exception& e) {
    throw InputError(path, fmt::format("cannot write image ({})", e.msg));
  }
  if (!ok) throw InputError(path, "cannot write image");
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw InputError(path, "cannot move the written image into place");
  }
}

}  // namespace slamm::io
