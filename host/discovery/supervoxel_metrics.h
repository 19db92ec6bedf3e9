// Superpixel-level quality of a LabelVideo against the ground-truth mask video, as LIBSVX
// measures supervoxels (Xu & Corso, "Evaluation of super-voxel methods for early video
// processing", CVPR 2012). Every label is a supervoxel s (the pixels carrying it in all frames);
// every ground-truth id is a segment g - the background (0) and robot links included, as in
// LIBSVX where every annotated region counts. Unlabelled pixels (-1) belong to no supervoxel.
#pragma once

#include "host/discovery/ground_truth.h"
#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

// 3D undersegmentation error: the mean over segments g of
//   UE(g) = (sum of |s| over the supervoxels s that overlap g  -  |g|) / |g|,
// the share of voxels that leak over g's boundary when g is rebuilt from supervoxels. 0 is
// perfect; it has no upper bound.
double undersegmentation_error(const LabelVideo& labels, const MaskVideo& truth);

// Boundary recall: the share of ground-truth boundary voxels within `tolerance_px` (Chebyshev,
// in the same frame) of a segmentation boundary voxel. A voxel is a boundary voxel when its
// right or lower neighbour in the frame has another id (within-frame), or - for the 3D recall
// only - the same pixel of the next frame does (between-frame). A per-frame method shares no id
// between frames, so every one of its voxels is a between-frame boundary and its 3D recall of
// between-frame boundaries is 1: compare per-frame and video methods on `spatial`.
struct BoundaryRecall {
  double spatiotemporal = 0;  // Xu & Corso's 3D boundary recall
  double spatial = 0;         // within-frame boundaries only (2D boundary recall over all frames)
};
BoundaryRecall boundary_recall(const LabelVideo& labels, const MaskVideo& truth, int tolerance_px = 2);

}  // namespace slamm::discovery
