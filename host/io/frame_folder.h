// The frame-folder data set layout (7-Scenes style, and what the simulator writes):
//   camera-intrinsics.txt         3x3 K of the depth camera
//   frame-NNNNNN.color.png        8-bit colour, registered to depth
//   frame-NNNNNN.depth.png        16-bit depth (millimetres unless told otherwise), 0 = invalid
//   frame-NNNNNN.pose.txt         optional 4x4 camera-to-world (read by the SLAM stage)
// Every malformed input is an InputError naming the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "host/core/image.h"
#include "host/core/intrinsics.h"

namespace slamm::io {

struct RgbdFrame {
  std::string id;  // "000150"
  Image<std::uint16_t> depth;
  Image<std::uint32_t> rgba;
};

class FrameFolder {
 public:
  // Lists the frames and reads the intrinsics; the image size comes from the first depth PNG.
  explicit FrameFolder(const std::filesystem::path& folder);

  const std::filesystem::path& folder() const noexcept { return folder_; }
  const Intrinsics& intrinsics() const noexcept { return intrinsics_; }
  std::size_t size() const noexcept { return ids_.size(); }
  const std::string& id(std::size_t i) const { return ids_.at(i); }

  // Reads frame i; its depth and colour must both have the camera's size, and its depth must
  // hold at least one valid reading.
  RgbdFrame load(std::size_t i) const;

  std::filesystem::path depth_path(std::size_t i) const;
  std::filesystem::path colour_path(std::size_t i) const;

 private:
  std::filesystem::path folder_;
  std::vector<std::string> ids_;
  Intrinsics intrinsics_;
};

// Parses a 3x3 K (whitespace-separated, row-major). Throws InputError.
Intrinsics read_intrinsics(const std::filesystem::path& path);

}  // namespace slamm::io
