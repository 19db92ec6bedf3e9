// The decision of motion verification (paper section III-C): which candidates C'_i moved while
// the robot manipulated them, and so become verified objects C_i, and which did not (the paper's
// white sheet on the desk). Evidence accumulates frame by frame: in each frame after Gamma, the
// share of a candidate's footprint (candidate_footprint.h) covered by motion regions.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/verify/candidate_footprint.h"

namespace slamm {

struct VerdictParams {
  // A frame counts as motion of a candidate when motion covers at least this share of its
  // footprint and at least min_pixels pixels of it. A box is larger than the object in it, and
  // a poke moves an object by a fraction of its size, so a fifth is already clear motion; the
  // sheet and other static candidates stay near zero (depth noise is cleaned away by Gamma).
  double min_share = 0.2;
  int min_pixels = 100;
  // A candidate is verified after this many such frames (not necessarily consecutive): one
  // frame could be a glitch of tracking or of the depth sensor.
  int min_frames = 3;
};

struct CandidateEvidence {
  int frames_seen = 0;     // frames in which the footprint was in view
  int frames_moving = 0;   // of those, frames that counted as motion
  int first_moving_frame = -1;
  double max_share = 0;
  bool verified(const VerdictParams& p) const { return frames_moving >= p.min_frames; }
};

class CandidateVerdicts {
 public:
  CandidateVerdicts(std::vector<OrientedBox> candidates, const Intrinsics& k, const VerdictParams& params = {});

  // One frame's motion mask (255 = motion, Gamma's cleaned regions) at the live camera pose, as
  // evidence for every candidate or, with `only`, for that one (the one being manipulated).
  // Throws std::invalid_argument when the mask is not the camera's size.
  void observe(int frame, const cv::Mat1b& motion, const Pose& world_from_camera,
               std::optional<std::size_t> only = std::nullopt);

  const std::vector<CandidateEvidence>& evidence() const noexcept { return evidence_; }
  bool verified(std::size_t candidate) const { return evidence_.at(candidate).verified(params_); }
  const VerdictParams& params() const noexcept { return params_; }

 private:
  std::vector<OrientedBox> boxes_;
  Intrinsics k_;
  VerdictParams params_;
  std::vector<CandidateEvidence> evidence_;
};

}  // namespace slamm
