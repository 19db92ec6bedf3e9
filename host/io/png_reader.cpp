#include "host/io/png_reader.h"

#include <fmt/format.h>
#include <png.h>

#include <array>
#include <cstring>
#include <fstream>
#include <memory>

#include "host/core/input_error.h"

namespace slamm::io {
namespace {

// Owns a png_image for the duration of one read; png_image_free is safe after any failure.
struct PngImage {
  png_image image{};
  PngImage() {
    image.version = PNG_IMAGE_VERSION;
  }
  ~PngImage() { png_image_free(&image); }
  PngImage(const PngImage&) = delete;
  PngImage& operator=(const PngImage&) = delete;
};

std::string problem(const png_image& image) {
  return fmt::format("unreadable or corrupt image ({})", image.message[0] ? image.message : "libpng error");
}

void begin(PngImage& png, const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path, "file not found");
  if (!has_png_signature(path)) throw InputError(path, "unreadable or corrupt image (not a PNG)");
  if (!png_image_begin_read_from_file(&png.image, path.c_str())) throw InputError(path, problem(png.image));
}

template <class T>
Image<T> finish(PngImage& png, const std::filesystem::path& path, std::uint32_t format) {
  png.image.format = format;
  Image<T> out(static_cast<int>(png.image.width), static_cast<int>(png.image.height));
  if (PNG_IMAGE_SIZE(png.image) != out.size() * sizeof(T)) {
    throw InputError(path, "unexpected PNG buffer size");  // guards the format/T pairing
  }
  if (!png_image_finish_read(&png.image, nullptr, out.pixels.data(), 0, nullptr)) {
    throw InputError(path, problem(png.image));
  }
  return out;
}

}  // namespace

bool has_png_signature(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::array<png_byte, 8> signature{};
  in.read(reinterpret_cast<char*>(signature.data()), signature.size());
  return in.gcount() == 8 && png_sig_cmp(signature.data(), 0, 8) == 0;
}

PngInfo read_png_info(const std::filesystem::path& path) {
  PngImage png;
  begin(png, path);
  const auto f = png.image.format;
  return {static_cast<int>(png.image.width), static_cast<int>(png.image.height),
          static_cast<int>(PNG_IMAGE_SAMPLE_CHANNELS(f)), (f & PNG_FORMAT_FLAG_LINEAR) != 0};
}

Image<std::uint16_t> read_png_gray16(const std::filesystem::path& path) {
  PngImage png;
  begin(png, path);
  const auto f = png.image.format;
  if (!(f & PNG_FORMAT_FLAG_LINEAR) || PNG_IMAGE_SAMPLE_CHANNELS(f) != 1) {
    throw InputError(path, fmt::format("depth must be a 16-bit single-channel image, got {}-bit {}-channel",
                                       (f & PNG_FORMAT_FLAG_LINEAR) ? 16 : 8, PNG_IMAGE_SAMPLE_CHANNELS(f)));
  }
  // 16-bit gray in, 16-bit gray out: libpng copies the samples without gamma processing.
  return finish<std::uint16_t>(png, path, PNG_FORMAT_LINEAR_Y);
}

Image<std::uint32_t> read_png_rgba8(const std::filesystem::path& path) {
  PngImage png;
  begin(png, path);
  return finish<std::uint32_t>(png, path, PNG_FORMAT_RGBA);
}

}  // namespace slamm::io
