// GBH, a baseline of D: hierarchical graph-based video segmentation (Grundmann, Kwatra, Han &
// Essa, CVPR 2010). A Felzenszwalb-Huttenlocher over-segmentation of the video volume (spatial
// 8-neighbours, temporal edges along backward flow), then a hierarchy: at each level the
// segments of the level below become the nodes of a region graph, weighted by chi-squared
// distances of their Lab and flow histograms, and are merged by the same criterion with a k
// that grows level by level.
#pragma once

#include <vector>

#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

struct GbhParams {
  // The voxel graph is built on the video downsampled by this factor per side (640x480 ->
  // 320x240 at 2, 768000 voxels for 10 frames); labels are carried back by guided upsampling.
  int downsample = 2;
  double smoothing_sigma = 1.0;  // Gaussian (full-resolution pixels) before downsampling, as FH
  int temporal_radius = 0;       // temporal edge to the voxel at the flow's target only
  // Over-segmentation: edge weight = Lab distance; FH threshold k / |C| with |C| in voxels.
  double voxel_k = 300.0;
  double voxel_min_size = 200;   // voxels
  // Region levels: weight 1 - (1 - chi2_colour)(1 - chi2_flow) in [0, 1], as Grundmann et al.
  int colour_bins = 20;          // per Lab channel
  int flow_bins = 16;            // flow orientations (plus one bin for still pixels)
  // Level l >= 1 merges with k_l = region_k * growth^(l-1) * (mean segment size at level 0), so
  // that k is independent of the resolution: an average base segment tolerates chi2 up to
  // region_k at level 1.
  double region_k = 0.2;
  double growth = 1.5;
  int max_levels = 12;           // levels above the over-segmentation; fewer when nothing merges
  // The output level: `level` >= 0 picks that level (clamped to the top); otherwise the level
  // whose segment count is closest to target_segments in ratio (|log(count / target)|), ties to
  // the lower level. 40 is about the number of surfaces of a table-top scene.
  int level = -1;
  int target_segments = 40;
};

// Level 0 is the over-segmentation; level l's label of a pixel is
// levels[l][base label of the pixel]. Ids of every level are compact (0..count-1).
struct GbhHierarchy {
  LabelVideo base;                       // full resolution, level-0 ids
  std::vector<std::vector<int>> levels;  // levels[0] = identity
  std::vector<int> counts;               // segments per level

  int size() const { return static_cast<int>(levels.size()); }
  LabelVideo level(int l) const;         // throws std::out_of_range
};

// Throws std::invalid_argument on a bad video or parameters.
GbhHierarchy gbh_hierarchy(const DiscoveryVideo& video, const GbhParams& params);

// The output level of a hierarchy under params' rule (see GbhParams::level).
int gbh_output_level(const GbhHierarchy& hierarchy, const GbhParams& params);

// The hierarchy's output level.
LabelVideo gbh_segment(const DiscoveryVideo& video, const GbhParams& params);

// GBH with the default parameters: the entry point `slamm discover --method gbh` dispatches to.
LabelVideo gbh_discovery(const DiscoveryVideo& video);

}  // namespace slamm::discovery
