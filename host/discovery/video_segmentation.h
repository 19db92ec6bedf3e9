// The types every appearance-discovery method (D and its baselines, DESIGN.md section 5) shares:
// a short RGB-D video in, one label map per frame out. Segmentation methods only produce
// labels; turning labels into object candidates (support plane, object size, contours,
// centroids) is one shared step, so the methods are compared on equal terms.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "host/core/intrinsics.h"
#include "host/core/pose.h"

namespace slamm::discovery {

struct DiscoveryFrame {
  cv::Mat3b bgr;     // colour, 8-bit BGR (OpenCV's order)
  cv::Mat1f depth;   // metres; 0 where invalid
  Pose T_wc = Pose::Identity();  // camera-to-world: estimated by SLAM, ground truth, or given
};

struct DiscoveryVideo {
  Intrinsics K;  // depth and colour are registered: one camera
  std::vector<DiscoveryFrame> frames;
};

// One CV_32S label map per frame, the frame's size. A spatio-temporal method gives one id to a
// segment across all the frames it spans; a per-frame method (Felzenszwalb-Huttenlocher) gives
// ids unique over the whole video but never shared between frames. -1 = unlabelled.
using LabelVideo = std::vector<cv::Mat1i>;

}  // namespace slamm::discovery

namespace slamm::discovery {

// Throws std::invalid_argument unless the video has frames, every frame's colour and depth have
// K's size, and every label map (when given) matches its frame: the methods rely on it.
void check_video(const DiscoveryVideo& video);
void check_labels(const DiscoveryVideo& video, const LabelVideo& labels);

}  // namespace slamm::discovery
