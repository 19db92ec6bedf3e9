// Camera trajectories in the TUM RGB-D format, one pose per line:
//   timestamp tx ty tz qx qy qz qw
// (seconds; camera-to-world translation in metres; unit quaternion, scalar last) - what the TUM
// benchmark's evaluate_ate.py / evaluate_rpe.py and evo read, and what groundtruth.txt holds.
#pragma once

#include <filesystem>
#include <span>
#include <vector>

#include "host/core/pose.h"

namespace slamm::io {

struct StampedPose {
  double timestamp = 0;  // seconds
  Pose pose = Pose::Identity();  // T_world_camera
};

// Writes one line per pose (timestamp with microseconds, the rest with 9 significant digits)
// after a '#' header, atomically (io::write_text_atomic). Throws InputError.
void write_tum_trajectory(const std::filesystem::path& path, std::span<const StampedPose> trajectory);

// Reads a trajectory in file order. Throws InputError naming the file and line for a line
// without 8 fields, a field that is not a finite number, or a quaternion whose norm is off 1 by
// more than kQuaternionNormTolerance (it is normalised otherwise, removing text rounding).
std::vector<StampedPose> read_tum_trajectory(const std::filesystem::path& path);

inline constexpr double kQuaternionNormTolerance = 1e-3;

}  // namespace slamm::io
