// PNG decoding through libpng's simplified API: 16-bit gray kept bit-exact (depth), anything
// else converted to 8-bit RGBA (colour). Failures are InputErrors carrying libpng's message.
#pragma once

#include <cstdint>
#include <filesystem>

#include "host/core/image.h"

namespace slamm::io {

struct PngInfo {
  int width = 0, height = 0;
  int channels = 0;    // 1 gray, 2 gray+alpha, 3 RGB, 4 RGBA
  bool sixteen_bit = false;
};

bool has_png_signature(const std::filesystem::path& path);
// Header only.
PngInfo read_png_info(const std::filesystem::path& path);
// Requires a 16-bit single-channel file; values are returned unchanged.
Image<std::uint16_t> read_png_gray16(const std::filesystem::path& path);
// Any PNG as RGBA8, R in the low byte.
Image<std::uint32_t> read_png_rgba8(const std::filesystem::path& path);

}  // namespace slamm::io
