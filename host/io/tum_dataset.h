// The TUM RGB-D benchmark layout (Sturm et al., IROS 2012):
//   rgb.txt, depth.txt     "timestamp filename" per line, '#' comments; files relative to the folder
//   rgb/*.png              8-bit colour
//   depth/*.png            16-bit depth, 5000 units per metre, 0 = invalid
//   groundtruth.txt        optional "timestamp tx ty tz qx qy qz qw" (motion capture, ~100 Hz)
//   camera-intrinsics.txt  optional 3x3 K (slamm's addition; TUM documents per-sequence K)
// Colour and depth are captured unsynchronised, so each depth frame is paired with the colour
// frame nearest in time, and ground truth is interpolated to the depth frame's time.
// Every malformed input is an InputError naming the file (and the line).
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/io/rgbd_dataset.h"
#include "host/io/trajectory_io.h"

namespace slamm::io {

inline constexpr const char* kTumRgbList = "rgb.txt";
inline constexpr const char* kTumDepthList = "depth.txt";
inline constexpr const char* kTumGroundTruth = "groundtruth.txt";
inline constexpr double kTumDepthScale = 1.0 / 5000.0;
// The benchmark's associate.py default: colour more than 20 ms from a depth frame belongs to
// another moment of a moving camera.
inline constexpr double kTumMaxColourGap = 0.02;
// Interpolating across a longer motion-capture dropout would invent a pose.
inline constexpr double kTumMaxGroundTruthGap = 0.1;
// Slack on those limits: TUM writes times to the microsecond, and a double holds ~1.3e9 s only
// to ~2e-7 s, so a gap written as exactly 0.1 s must not read as 0.1000002 s and be refused.
inline constexpr double kTumTimeTolerance = 1e-6;

class TumDataset final : public RgbdDataset {
 public:
  // Reads the lists, associates them and interpolates the ground truth; the image size comes
  // from the first associated depth PNG.
  explicit TumDataset(const std::filesystem::path& folder, double depth_scale = kTumDepthScale);

  const std::filesystem::path& path() const noexcept override { return folder_; }
  const Intrinsics& intrinsics() const noexcept override { return intrinsics_; }
  double depth_scale() const noexcept override { return depth_scale_; }
  std::size_t size() const noexcept override { return frames_.size(); }
  bool has_ground_truth() const noexcept override { return has_ground_truth_; }
  RgbdFrame load(std::size_t i) const override;

  // The associated frame i without reading its images.
  double timestamp(std::size_t i) const { return frames_.at(i).timestamp; }
  std::optional<Pose> ground_truth(std::size_t i) const { return frames_.at(i).ground_truth; }
  const std::filesystem::path& depth_path(std::size_t i) const { return frames_.at(i).depth; }
  const std::filesystem::path& colour_path(std::size_t i) const { return frames_.at(i).colour; }

 private:
  struct Entry {
    std::string id;  // the depth timestamp as written in depth.txt
    double timestamp = 0;
    std::filesystem::path depth, colour;
    std::optional<Pose> ground_truth;
  };
  std::filesystem::path folder_;
  std::vector<Entry> frames_;
  Intrinsics intrinsics_;
  double depth_scale_;
  bool has_ground_truth_ = false;
};

// The pose at time t from a trajectory sorted by time: linear in translation and slerp in
// rotation between the samples either side; a sample at exactly t is returned as is. None when
// t is outside the trajectory or the bracketing samples are more than max_gap seconds apart
// (beyond kTumTimeTolerance).
std::optional<Pose> interpolate_pose(std::span<const StampedPose> sorted, double t,
                                     double max_gap = kTumMaxGroundTruthGap);

}  // namespace slamm::io
