// The last step of D: spatio-temporal superpixels are much smaller than objects, so adjacent ones
// that look alike and lie on one continuous surface are merged into object-level segments.
// Colour alone would join an object to a table of its colour; depth alone would join a sheet of
// paper to the desk it lies on. So every superpixel is first classed by where its depth points
// lie relative to the dominant support plane (support_plane.h, found from depth alone): on the
// plane (the table top, a sheet on it), above it (objects, their every face) or below it (the
// floor, the table's sides), and no merge crosses classes. Within a class:
//   - on or below the plane, two segments merge when their mean colours are close (lightness
//     weighted less than chroma: shading changes lightness, not hue) and their shared boundary
//     is continuous in depth;
//   - above the plane, also when their boundary is continuous in depth over most of its length
//     whatever their colours: the faces and parts of one object (a two-tone object, a box's lit
//     and shaded faces) meet without a depth step, two objects meet across one (or not at all).
// Only the video's colour and depth are read, never ground truth.
#pragma once

#include "host/discovery/support_plane.h"
#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

struct MergeParams {
  // Colour distance of two segments' mean CIELab colours (OpenCV's float Lab: L in [0, 100]):
  // sqrt((lightness_weight dL)^2 + da^2 + db^2). The means are the merged segments' own, updated
  // as they grow.
  double lightness_weight = 0.3;
  double max_colour_distance = 9.0;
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
  // Above the plane, segments whose boundary has at least min_depth_pairs depth pairs of which
  // min_surface_fraction are continuous merge whatever their colours (one object's parts).
  double min_surface_fraction = 0.8;
  // Classes by height above the plane: a depth point within plane_band_m of it is on it (the
  // support plane's RANSAC band is 1.5 cm; depth noise at 1 m a few mm), above or below beyond
  // that. A segment takes the class most of its depth points have; one without depth points
  // (no depth) merges with any class by colour. use_support_plane = false (or no plane found)
  // classes everything alike: colour and depth continuity alone.
  bool use_support_plane = true;
  double plane_band_m = 0.012;
};

// Agglomerative merging: repeatedly joins the adjacent (4-neighbours in any frame) pair of
// segments with the smallest colour distance that passes the tests above, updating the joint
// colour mean, class counts and boundary, until no pair passes. `plane` null: fitted from the
// video's depth (fit_support_plane) when params.use_support_plane. Returns compact ids (0..n-1,
// ordered by first pixel); unlabelled pixels (-1) stay unlabelled. Deterministic.
LabelVideo merge_superpixels(const DiscoveryVideo& video, const LabelVideo& superpixels, const MergeParams& params = {},
                             const SupportPlane* plane = nullptr);

}  // namespace slamm::discovery
