// How far an estimated camera trajectory is from ground truth, with the TUM RGB-D benchmark's
// measures (Sturm et al., IROS 2012): absolute trajectory error (ATE) and relative pose error
// (RPE) between consecutive frames.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "host/core/pose.h"

namespace slamm {

struct TrajectoryErrors {
  std::size_t pairs = 0;           // frames with ground truth (ATE terms)
  std::size_t relative_pairs = 0;  // consecutive frames both with ground truth (RPE terms)
  // RMSE of the translation differences as given: the caller anchors the estimate at ground
  // truth (SLAM starts at ground-truth pose 0), so drift is not hidden by a fit.
  double ate_rmse_m = 0;
  // The same after the rigid motion (no scale) that best maps the estimated positions onto the
  // ground-truth ones (Umeyama): the shape error alone, what evaluate_ate.py reports.
  double ate_rmse_aligned_m = 0;
  // Of E_i = (G_i^-1 G_{i+1})^-1 (P_i^-1 P_{i+1}): RMSE of |translation(E_i)| and of its
  // rotation angle in degrees. Independent of any global alignment.
  double rpe_trans_rmse_m = 0;
  double rpe_rot_rmse_deg = 0;
};

// estimate[i] and ground_truth[i] are camera-to-world poses of frame i; frames without ground
// truth are skipped. The spans must have the same length (std::invalid_argument otherwise). A
// measure with no terms (no ground truth, or no consecutive pair) is NaN, never a perfect 0.
TrajectoryErrors trajectory_errors(std::span<const Pose> estimate, std::span<const std::optional<Pose>> ground_truth);

}  // namespace slamm
