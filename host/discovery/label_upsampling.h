// Carries labels from the working video (downsampled) back to the full frames. Nearest-
// neighbour upsampling would leave factor-sized stairs along every segment boundary; instead each
// full-resolution pixel takes, of the labels of the 3x3 working pixels around the nearest one,
// the one whose segment (in that frame) it resembles most in colour and depth, with a small
// penalty for distance - a joint (guided) upsampling that puts the boundary back on the image
// edge. 3x3 rather than the 2x2 that surround the pixel: a working pixel on an edge mixes both
// sides and may carry the label of neither, and a thin part (a tape dispenser's end cap) may be
// one working pixel wide, so the right label can be a pixel further off.
#pragma once

#include "host/discovery/video_segmentation.h"
#include "host/discovery/working_video.h"

namespace slamm::discovery {

struct UpsamplingParams {
  double sigma_colour = 8.0;   // Lab units
  double sigma_depth = 0.03;   // metres
  double sigma_position = 1.0; // working pixels: prefers the nearest label when colour and depth tie
  int reach = 1;               // candidates: the (2 reach + 1)^2 working pixels around the nearest one
};

// low: one label map per frame of work's size, ids >= 0. Returns maps of the video's size; pixels
// beyond the last working row/column (when the size is not a multiple of the factor) are
// labelled too. Every label of a working frame keeps at least one pixel in its full frame (at
// the centre of one of its working pixels when it wins none): no segment is lost.
LabelVideo upsample_labels(const DiscoveryVideo& video, const WorkingVideo& work, const LabelVideo& low,
                           const UpsamplingParams& params = {});

}  // namespace slamm::discovery
