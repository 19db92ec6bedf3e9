// A recorded-looking RGB-D sequence of the analytic scene (tests/support/analytic_scene.h plus
// a back wall), rendered exactly from a known camera trajectory and written as a frame-folder
// data set with pose files: the end-to-end check of tracking and fusion against exact ground
// truth.
#pragma once

#include <filesystem>
#include <vector>

#include "host/core/intrinsics.h"
#include "host/core/pose.h"

namespace slamm::test {

struct SyntheticSequence {
  Intrinsics intrinsics;
  std::vector<Pose> world_from_camera;
};

// Writes `frames` frames to `folder`: the camera starts at the origin and moves `step` metres
// and `step_deg` degrees per frame along a smooth path.
SyntheticSequence write_synthetic_sequence(const std::filesystem::path& folder, int frames, double step = 0.01,
                                           double step_deg = 0.5, int width = 320, int height = 240);

}  // namespace slamm::test
