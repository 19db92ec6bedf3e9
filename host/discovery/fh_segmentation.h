// Felzenszwalb-Huttenlocher graph-based segmentation ("Efficient graph-based image
// segmentation", IJCV 2004), frame by frame: the paper's first baseline (EGBIS). OpenCV's
// ximgproc GraphSegmentation implements it on the colour image's 8-connected grid with
// Euclidean RGB edge weights.
#pragma once

#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

struct FhParams {
  // Gaussian smoothing before building the graph; 0.8 is the authors' recommendation.
  double sigma = 0.8;
  // Scale of the merging threshold tau(C) = k / |C| (colour distances in 0..255 units): larger
  // k, larger segments. 500 is the authors' setting for 320x240 images ...
  float k = 500;
  // ... and segments smaller than this share of the image are merged into a neighbour afterwards
  // (0.0005 is 154 px at 640x480; the smallest object the candidates admit is 123 px).
  double min_size_fraction = 0.0005;
};

// One label map per frame; ids are unique over the whole video and never shared between frames.
LabelVideo segment_fh(const DiscoveryVideo& video, const FhParams& params = {});

}  // namespace slamm::discovery
