// `slamm fuse`: dense SLAM of a recorded RGB-D sequence (frame folder or TUM) - track, fuse,
// ray cast every frame - and its outputs: trajectory, mesh (glTF + PLY), metrics and ray-cast
// figures.
#pragma once

#include <filesystem>
#include <array>
#include <optional>

#include "host/io/rgbd_dataset.h"

namespace slamm {

struct FuseOptions {
  std::filesystem::path dataset;
  std::filesystem::path out;
  int resolution = 256;
  std::optional<double> volume_size;  // metres; default: fit from the first frame's depth
  std::optional<std::size_t> max_frames;
  io::DatasetFormat format = io::DatasetFormat::Auto;
  std::optional<double> depth_scale;
  int raycast_every = 10;             // OUT/raycast/NNNNNN.png every this many frames
  std::optional<float> photometric_weight;  // E's RGB term against its point-to-plane term
  std::optional<std::array<int, 3>> icp_iterations;  // per level, fine to coarse
  std::optional<int> reference_level;  // pyramid level E's reference is ray cast at
  std::optional<double> truncation_voxels;  // mu of the TSDF in voxels
  bool ground_truth_poses = false;  // fuse at the data set's poses (tracking still runs and is scored)
};

// Runs the job; prints a progress line; throws InputError / engine errors on bad input.
void run_fuse(const FuseOptions& options);

}  // namespace slamm
