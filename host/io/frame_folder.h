// The frame-folder data set layout (7-Scenes style, and what the simulator writes):
//   camera-intrinsics.txt         3x3 K of the depth camera
//   frame-NNNNNN.color.png        8-bit colour, registered to depth
//   frame-NNNNNN.depth.png        16-bit depth (millimetres unless told otherwise), 0 = invalid
//   frame-NNNNNN.pose.txt         optional 4x4 camera-to-world, row-major; all frames or none
//   frame-rate.txt                optional: one number, the frames' rate in Hz (frame NNNNNN is
//                                 at NNNNNN / rate s); `slamm sim` writes it, 7-Scenes has none
// Every malformed input is an InputError naming the file.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/io/rgbd_dataset.h"

namespace slamm::io {

// Millimetres, as 7-Scenes and the simulator store depth.
inline constexpr double kFrameFolderDepthScale = 0.001;
// The rate of a folder without frame-rate.txt: 7-Scenes records with a Kinect v1 at 30 Hz.
inline constexpr double kFrameFolderRate = 30.0;
inline constexpr const char* kFrameRateFile = "frame-rate.txt";

class FrameFolder final : public RgbdDataset {
 public:
  // Lists the frames, reads the intrinsics, the frame rate and the pose files (when there are
  // any); the image size comes from the first depth PNG.
  explicit FrameFolder(const std::filesystem::path& folder, double depth_scale = kFrameFolderDepthScale);

  const std::filesystem::path& folder() const noexcept { return folder_; }
  const std::filesystem::path& path() const noexcept override { return folder_; }
  const Intrinsics& intrinsics() const noexcept override { return intrinsics_; }
  double depth_scale() const noexcept override { return depth_scale_; }
  std::size_t size() const noexcept override { return ids_.size(); }
  bool has_ground_truth() const noexcept override { return !poses_.empty(); }
  const std::string& id(std::size_t i) const { return ids_.at(i); }
  double rate() const noexcept { return rate_; }  // Hz: frame-rate.txt, else kFrameFolderRate

  // Reads frame i; its depth and colour must both have the camera's size, and its depth must
  // hold at least one valid reading. timestamp = frame number / rate() s.
  RgbdFrame load(std::size_t i) const override;

  // Frame i's pose (camera-to-world, orthonormalized) when the folder has pose files.
  std::optional<Pose> ground_truth(std::size_t i) const;

  std::filesystem::path depth_path(std::size_t i) const;
  std::filesystem::path colour_path(std::size_t i) const;
  std::filesystem::path pose_path(std::size_t i) const;

 private:
  std::filesystem::path folder_;
  std::vector<std::string> ids_;
  std::vector<Pose> poses_;  // empty, or one per frame
  Intrinsics intrinsics_;
  double depth_scale_;
  double rate_ = kFrameFolderRate;
};

// Parses a 3x3 K (whitespace-separated, row-major). Throws InputError.
Intrinsics read_intrinsics(const std::filesystem::path& path);

// Parses frame-rate.txt: one positive finite number (Hz). Throws InputError.
double read_frame_rate(const std::filesystem::path& path);

// Parses a 4x4 rigid transform (whitespace-separated, row-major) and removes its rounding
// (orthonormalized). Throws InputError when it is not 16 finite numbers forming a rigid motion.
Pose read_pose_matrix(const std::filesystem::path& path);

}  // namespace slamm::io
