#include "host/slam/trajectory_metrics.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace slamm {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double rms(double sum_of_squares, std::size_t n) {
  return n == 0 ? kNaN : std::sqrt(sum_of_squares / static_cast<double>(n));
}

}  // namespace

TrajectoryErrors trajectory_errors(std::span<const Pose> estimate, std::span<const std::optional<Pose>> ground_truth) {
  if (estimate.size() != ground_truth.size()) {
    throw std::invalid_argument(fmt::format("trajectory_errors: {} estimated poses but {} ground-truth entries",
                                            estimate.size(), ground_truth.size()));
  }
  TrajectoryErrors out;
  for (const auto& g : ground_truth) {
    if (g) ++out.pairs;
  }

  // Positions as 3xN columns for Umeyama.
  Eigen::Matrix3Xd estimated(3, static_cast<Eigen::Index>(out.pairs)), truth(3, static_cast<Eigen::Index>(out.pairs));
  double ate_sum = 0;
  Eigen::Index column = 0;
  for (std::size_t i = 0; i < estimate.size(); ++i) {
    if (!ground_truth[i]) continue;
    estimated.col(column) = estimate[i].translation();
    truth.col(column) = ground_truth[i]->translation();
    ate_sum += (estimate[i].translation() - ground_truth[i]->translation()).squaredNorm();
    ++column;
  }
  out.ate_rmse_m = rms(ate_sum, out.pairs);

  if (out.pairs == 0) {
    out.ate_rmse_aligned_m = kNaN;
  } else {
    const Eigen::Matrix4d alignment = Eigen::umeyama(estimated, truth, /*with_scaling=*/false);
    const Eigen::Matrix3Xd aligned =
        (alignment.topLeftCorner<3, 3>() * estimated).colwise() + alignment.topRightCorner<3, 1>();
    out.ate_rmse_aligned_m = rms((aligned - truth).colwise().squaredNorm().sum(), out.pairs);
  }

  double trans_sum = 0, rot_sum = 0;
  for (std::size_t i = 0; i + 1 < estimate.size(); ++i) {
    if (!ground_truth[i] || !ground_truth[i + 1]) continue;
    const Pose true_motion = ground_truth[i]->inverse() * *ground_truth[i + 1];
    const Pose estimated_motion = estimate[i].inverse() * estimate[i + 1];
    const Pose error = true_motion.inverse() * estimated_motion;
    trans_sum += error.translation().squaredNorm();
    // Through the quaternion (atan2), which stays accurate for the tiny angles of a good
    // estimate where acos of the trace does not.
    const double degrees = Eigen::AngleAxisd(error.linear()).angle() * 180.0 / std::numbers::pi;
    rot_sum += degrees * degrees;
    ++out.relative_pairs;
  }
  out.rpe_trans_rmse_m = rms(trans_sum, out.relative_pairs);
  out.rpe_rot_rmse_deg = rms(rot_sum, out.relative_pairs);
  return out;
}

}  // namespace slamm
