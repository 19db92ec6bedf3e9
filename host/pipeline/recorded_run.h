// `slamm run --dataset DIR|FILE.bag` (issue 6; issue 7's recorded runs): the loop on a recorded
// sequence with no robot in view - explore (E and F on the first frames: S_0), discover (D on K
// of them: candidates), then watch every later frame: E tracks it against S_0 without fusing
// (things move), Gamma compares it with S_0's virtual view, and every candidate gathers the
// motion that is new in its footprint since the watch began. A candidate whose footprint moved
// is a verified object; one that did not is rejected with the reason. Nothing is manipulated,
// and no model is learned yet (report.json says so).
//
// Writes OUT/report.json (objects: the verified candidates with their boxes; rejected: the rest,
// with why), OUT/verification.json (the motion evidence per candidate), OUT/candidates.json,
// OUT/trajectory.txt, OUT/scene.glb/.ply, OUT/metrics.json and OUT/figures/ (discovery overlays,
// each candidate's frame of strongest motion).
#pragma once

#include <filesystem>
#include <optional>

#include "host/io/rgbd_dataset.h"

namespace slamm {

struct RecordedRunOptions {
  std::filesystem::path dataset;  // a frame folder, a TUM folder or a .bag
  io::DatasetFormat format = io::DatasetFormat::Auto;
  std::optional<double> depth_scale;
  ros1::RgbdTopics topics;  // a bag's
  std::filesystem::path out;
  int explore_frames = 60;   // the first frames, before anything moves: S_0 and discovery
  int discovery_frames = 10;  // K, spread evenly over them
  int resolution = 256;
};

// Throws InputError on bad input (naming the data set or the flag), std::runtime_error when a
// stage cannot go on.
void run_recorded(const RecordedRunOptions& options);

}  // namespace slamm
