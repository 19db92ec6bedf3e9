// Carries labels from the working video (downsampled) back to the full frames. Nearest-
// neighbour upsampling would leave factor-sized stairs along every segment boundary; instead each
// full-resolution pixel takes, of the labels of the 2x2 working pixels around it, the one whose
// segment (in that frame) it resembles most in colour and depth - a joint (guided) upsampling
// that puts the boundary back on the image edge.
#pragma once

#include "host/discovery/video_segmentation.h"
#include "host/discovery/working_video.h"

namespace slamm::discovery {

struct UpsamplingParams {
  double sigma_colour = 8.0;   // Lab units
  double sigma_depth = 0.03;   // metres
  double sigma_position = 1.0; // working pixels: prefers the nearest label when colour and depth tie
};

// low: one label map per frame of work's size, ids >= 0. Returns maps of the video's size; pixels
// beyond the last working row/column (when the size is not a multiple of the factor) are
// labelled too.
LabelVideo upsample_labels(const DiscoveryVideo& video, const WorkingVideo& work, const LabelVideo& low,
                           const UpsamplingParams& params = {});

}  // namespace slamm::discovery
