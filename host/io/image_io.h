// Reading and writing the PNGs of RGB-D data sets, with errors that name the file.
#pragma once

#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <filesystem>

#include "host/core/image.h"

namespace slamm::io {

// 16-bit single-channel depth PNG, values unchanged. Throws InputError when missing,
// unreadable, or not 16-bit single-channel.
Image<std::uint16_t> read_depth_png(const std::filesystem::path& path);
// Colour (or gray) PNG or JPEG as RGBA8. Throws InputError when missing or unreadable.
Image<std::uint32_t> read_colour_image(const std::filesystem::path& path);

// RGBA8 (R in the low byte, as slamm's images hold colour) as OpenCV's 8-bit BGR.
cv::Mat3b bgr_from_rgba(const Image<std::uint32_t>& rgba);

// Writes an image through a temporary file in the same folder and renames it into place, so
// an interrupted run never leaves a partial file under the final name. Throws InputError.
void write_image_atomic(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace slamm::io
