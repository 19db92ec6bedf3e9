// `slamm discover`: appearance-based object discovery (DESIGN.md section 5, D) on K frames of a
// recorded data set, by one method or all of them; writes
//   OUT/candidates.json  per method: the candidates C' (contours per frame, centroid, extents)
//   OUT/metrics.json     per method: timings, counts and - where the data set has ground-truth
//                        masks - per-frame and mean pixel precision/recall (paper section VI-A),
//                        per scene item its recall, per candidate what it lies on (background =
//                        table and floor), 3D undersegmentation error and boundary recall (LIBSVX)
//   OUT/pr.json          (with masks) per method the per-frame precision/recall, their means and
//                        the seconds per stage; OUT/pr.png the same as the paper's Fig. 10
//   OUT/segments/<method>_<frame id>.png  segments and candidate contours on a few frames
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "host/io/rgbd_dataset.h"
#include "host/pipeline/discovery_input.h"

namespace slamm {

struct DiscoverOptions {
  std::filesystem::path dataset;
  std::filesystem::path out;
  std::string method = "all";  // a name of discovery::segmentation_methods(), or all
  FrameRange frames;
  int overlays = -1;  // frames with a segments picture per method, spread evenly; -1: every frame
  io::DatasetFormat format = io::DatasetFormat::Auto;
  std::optional<double> depth_scale;
};

// Throws InputError / std::invalid_argument (naming the file or flag) on bad input.
void run_discover(const DiscoverOptions& options);

}  // namespace slamm
