// The last step of D: spatio-temporal superpixels are much smaller than objects, so adjacent ones
// that look alike and lie on one continuous surface are merged into object-level segments.
// Colour alone would join an object to a table of its colour; depth alone would join a sheet of
// paper to the desk it lies on: a merge needs both.
#pragma once

#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

struct MergeParams {
  int bins_per_channel = 12;         // marginal Lab histograms (region_histograms.h)
  double max_colour_distance = 0.25; // chi-squared distance in [0, 1] below which colours match
  // Depth continuity is judged across each boundary between the pixels `depth_probe` pixels
  // inside either segment (the labels' edge may be a pixel or two off the depth edge): a pair is
  // continuous when |z_a - z_b| <= depth_jump_m + depth_jump_relative * z.
  int depth_probe = 2;
  double depth_jump_m = 0.01;
  double depth_jump_relative = 0.03;
  // Two segments lie on one surface when at least this fraction of their boundary pairs with
  // depth on both sides is continuous. An object standing on a table touches it along its
  // bottom edge only, a minority of the boundary they share.
  double min_continuous_fraction = 0.6;
  // Boundaries with fewer depth pairs than this are judged by colour alone (no depth there).
  int min_depth_pairs = 10;
};

// Agglomerative merging: repeatedly joins the adjacent (4-neighbours in any frame) pair of
// segments with the smallest colour distance that passes both tests, updating the joint
// histogram and boundary, until no pair passes. Returns compact ids (0..n-1, ordered by first
// pixel); unlabelled pixels (-1) stay unlabelled. Deterministic.
LabelVideo merge_superpixels(const DiscoveryVideo& video, const LabelVideo& superpixels, const MergeParams& params = {});

}  // namespace slamm::discovery
