// The paper's evaluation of appearance discovery (section VI-A, Fig. 10): pixel-level precision
// and recall of object pixels, per frame. Each discovered segment is matched to the ground-truth
// object it overlaps most; its pixels on that object are its true positives.
//   precision = matched object pixels / pixels the method calls object (candidates' pixels)
//   recall    = matched object pixels / ground-truth object pixels
// Decals (the paper sheet, kDecalMaskBase + d) are scene items like objects: appearance alone
// cannot tell the sheet is not an object, so finding it is right and missing it lowers recall.
// Robot pixels (ids >= kRobotMaskBase) count for neither: the pipeline masks the robot out by
// its joint state before discovery (DESIGN.md section 5, Robot).
// Empty cases, as scikit-learn's zero_division=1: a frame where the method calls nothing has
// precision 1 (it claimed nothing wrong), a frame without objects has recall 1.
#pragma once

#include <cstddef>
#include <vector>

#include <opencv2/core.hpp>

#include "host/discovery/ground_truth.h"
#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

struct FramePr {
  std::size_t called = 0;   // pixels of the method's candidates (robot pixels left out)
  std::size_t matched = 0;  // of those, on the object their segment overlaps most
  std::size_t truth = 0;    // ground-truth object pixels
  double precision = 1, recall = 1, f1 = 1;
};

struct VideoPr {
  std::vector<FramePr> frames;
  double precision_mean = 0, recall_mean = 0, f1_mean = 0;  // means of the per-frame values
};

// discovered: the candidates' labels, -1 elsewhere (candidate_label_video); truth: the mask.
// Throws std::invalid_argument when the sizes differ.
FramePr frame_pr(const cv::Mat1i& discovered, const cv::Mat_<std::uint16_t>& truth);
VideoPr video_pr(const LabelVideo& discovered, const MaskVideo& truth);

// Per scene item (object or decal) over the video: how much of it the candidates found, by the
// same matching as frame_pr (per frame, each segment counts for the item it overlaps most).
struct ItemCoverage {
  std::uint16_t id = 0;
  std::size_t truth = 0;    // its pixels over all frames
  std::size_t matched = 0;  // of those, in segments matched to it
  double recall = 0;        // matched / truth
};
// Items in increasing id order, every item that shows in some frame.
std::vector<ItemCoverage> item_coverage(const LabelVideo& discovered, const MaskVideo& truth);

// Per discovered segment (label >= 0) over the video: what it lies on. background = mask id 0
// (the table, the floor, everything that is no scene item); robot pixels are left out.
struct SegmentPurity {
  int label = 0;
  std::size_t pixels = 0, background = 0;
  std::uint16_t item = 0;        // the scene item it overlaps most over the video (0: none)
  std::size_t item_pixels = 0;   // its pixels on that item
  double background_fraction() const {
    return pixels > 0 ? static_cast<double>(background) / static_cast<double>(pixels) : 0.0;
  }
};
// Segments in increasing label order; a segment on robot pixels only is left out.
std::vector<SegmentPurity> segment_purity(const LabelVideo& discovered, const MaskVideo& truth);

}  // namespace slamm::discovery
