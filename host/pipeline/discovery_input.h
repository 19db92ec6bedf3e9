// The input of appearance discovery from a recorded data set: K frames [first, first + K*stride)
// taken every `stride` frames, as a DiscoveryVideo, with the simulator's ground-truth instance
// masks (frame-NNNNNN.mask.png) when the data set has them.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "host/discovery/ground_truth.h"
#include "host/discovery/video_segmentation.h"
#include "host/io/rgbd_dataset.h"
#include "host/sim/scene_renderer.h"

namespace slamm {

struct FrameRange {
  std::size_t first = 0;
  std::size_t count = 10;  // K
  std::size_t stride = 1;
};

struct DiscoveryInput {
  discovery::DiscoveryVideo video;
  std::vector<std::string> frame_ids;  // the data set's id of each video frame
  // Poses: the data set's ground truth when every chosen frame has one; otherwise identity for
  // all of them (no frame is mixed with another's frame of reference), which is right only for a
  // still camera. The scene SLAM's poses replace them once discovery runs inside `slamm run`.
  bool ground_truth_poses = false;
  // One mask per frame when the first chosen frame has a mask file; then every one must.
  std::optional<discovery::MaskVideo> truth;
};

// Throws InputError naming the data set when the range is empty or runs past its end, and the
// file when a frame or mask cannot be read.
DiscoveryInput load_discovery_input(const io::RgbdDataset& dataset, const FrameRange& range);

// A simulated camera frame as discovery's input, at the camera pose T_wc (the simulator's, or
// the scene SLAM's estimate).
discovery::DiscoveryFrame discovery_frame(const SimFrame& frame, const Pose& T_wc);

// A data set's frame as discovery's input, at the camera pose T_wc.
discovery::DiscoveryFrame discovery_frame(const io::RgbdFrame& frame, double depth_scale, const Pose& T_wc);

// Where the simulator puts frame `id`'s mask: DIR/frame-<id>.mask.png.
std::filesystem::path mask_path(const io::RgbdDataset& dataset, const std::string& frame_id);

}  // namespace slamm
