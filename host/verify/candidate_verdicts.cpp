#include "host/verify/candidate_verdicts.h"

#include <stdexcept>

namespace slamm {

CandidateVerdicts::CandidateVerdicts(std::vector<OrientedBox> candidates, const Intrinsics& k,
                                     const VerdictParams& params)
    : boxes_(std::move(candidates)), k_(k), params_(params), evidence_(boxes_.size()) {}

void CandidateVerdicts::observe(int frame, const cv::Mat1b& motion, const Pose& world_from_camera,
                                std::optional<std::size_t> only) {
  if (motion.cols != k_.width || motion.rows != k_.height) {
    throw std::invalid_argument("candidate verdicts: the motion mask is not the camera's size");
  }
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    if (only && *only != i) continue;
    const auto footprint = box_footprint(boxes_[i], world_from_camera, k_);
    if (!footprint) continue;
    CandidateEvidence& e = evidence_[i];
    ++e.frames_seen;
    const int area = cv::countNonZero(*footprint);
    const int moving = cv::countNonZero(motion & *footprint);
    const double share = static_cast<double>(moving) / area;
    e.max_share = std::max(e.max_share, share);
    if (share >= params_.min_share && moving >= params_.min_pixels) {
      if (e.frames_moving == 0) e.first_moving_frame = frame;
      ++e.frames_moving;
    }
  }
}

}  // namespace slamm
