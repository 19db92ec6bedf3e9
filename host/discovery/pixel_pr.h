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

}  // namespace slamm::discovery
