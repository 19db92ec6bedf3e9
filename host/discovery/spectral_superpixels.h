// D, the proposed appearance discovery (DESIGN.md section 5; Ghafarianzadeh et al., BMVC 2014):
// spatio-temporal superpixels by sparse spectral clustering of the pixel graph of a short
// RGB-D video, then merged into object-level segments (superpixel_merge.h).
#pragma once

#include <cstdint>

#include "host/discovery/superpixel_merge.h"
#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

struct SpectralParams {
  // The graph is built on the video downsampled by this factor per side (640x480 -> 160x120 at 4,
  // 19200 nodes per frame); labels are carried back to full resolution by guided upsampling.
  int downsample = 4;
  double spatial_radius = 2.0;  // working pixels: 12 spatial neighbours
  int temporal_radius = 1;      // 3x3 neighbourhood around the backward flow's target
  // Affinity w = exp(-|dLab|^2/sc^2 - |dx|^2/sx^2 - dz^2/(sd z)^2), the depth term only where both
  // pixels have depth. sd is relative: a slanted table changes depth with distance.
  double sigma_colour = 10.0;   // Lab units; across object edges |dLab| is typically 20-60
  double sigma_position = 2.0;  // working pixels
  double sigma_depth = 0.03;    // fraction of the depth z
  int eigenvectors = 30;        // k of the Nystrom approximation: on the simulator's table-top
                                // 20 already separate every item; 30 leave room for more
  double sample_ratio = 0.3;    // of the nodes sampled for it
  double eigen_tolerance = 1e-2;// Lanczos residual relative to the eigenvalue: k-means needs the
                                // embedding's clusters, not eigenvectors to many digits (and at
                                // this tolerance Lanczos runs in single precision, nystrom.h)
  int superpixels = 200;        // k-means clusters over the whole video (before splitting into
                                // connected pieces)
  int min_superpixel_size = 24; // working voxels; smaller pieces join their most similar neighbour
  // A k-means cluster is split into pieces connected by edges of at least this affinity (about
  // |dLab| <= 1.2 sigma_colour between adjacent pixels): weaker links, chains of mixed pixels
  // along a slanted edge, made a sheet's corner and the table beside it one superpixel.
  double min_link_affinity = 0.2;
  int kmeans_iterations = 20;
  std::uint32_t seed = 1;       // of the sample and of k-means: equal seeds give equal labels
};

// Wall-clock seconds of each stage (the issue asks for the split).
struct SpectralTimings {
  double flow = 0;        // downsampling, Lab, DIS optical flow
  double affinities = 0;  // graph neighbourhoods and weights
  double eigen = 0;       // Nystrom: sampled block, Lanczos, extension
  double kmeans = 0;
  double labelling = 0;   // connected pieces, small-piece clean-up, upsampling to full size
  double merge = 0;       // merge_superpixels (spectral_segments only)
};

// Spatio-temporal superpixels: one id per superpixel across all frames it spans, compact ids,
// no unlabelled pixels. Throws std::invalid_argument on a bad video or parameters.
LabelVideo spectral_superpixels(const DiscoveryVideo& video, const SpectralParams& params,
                                SpectralTimings* timings = nullptr);

// Superpixels, then merged into object-level segments.
LabelVideo spectral_segments(const DiscoveryVideo& video, const SpectralParams& params, const MergeParams& merge,
                             SpectralTimings* timings = nullptr);

// D with the default parameters: the entry point `slamm discover --method ssc` dispatches to.
LabelVideo spectral_discovery(const DiscoveryVideo& video);

}  // namespace slamm::discovery
