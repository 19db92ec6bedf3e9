#include "robot/hardware/joint_trajectory.h"

#include <algorithm>
#include <cmath>

namespace slamm::hardware {

double JointTrajectory::duration() const {
  double d = 0;
  for (const auto& w : arms) {
    if (!w.empty()) d = std::max(d, w.back().time);
  }
  return d;
}

ArmSpline::ArmSpline(const std::vector<ArmWaypoint>& waypoints, const JointVector& start) {
  // Knots: the start at t = 0 unless a waypoint is there already (it then is the start).
  if (waypoints.empty() || waypoints.front().time > 0) {
    times_.push_back(0);
    positions_.push_back(start);
  }
  for (const ArmWaypoint& w : waypoints) {
    times_.push_back(w.time);
    positions_.push_back(w.q);
  }
  const std::size_t n = times_.size();
  velocities_.assign(n, JointVector::Zero());  // at rest at both ends
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = times_[i] - times_[i - 1], h1 = times_[i + 1] - times_[i];
    for (Eigen::Index j = 0; j < robot::kArmDof; ++j) {
      const double d0 = (positions_[i][j] - positions_[i - 1][j]) / h0;
      const double d1 = (positions_[i + 1][j] - positions_[i][j]) / h1;
      if (d0 * d1 <= 0) continue;  // reversal or a pause: stop there
      const double v = (h1 * d0 + h0 * d1) / (h0 + h1);
      velocities_[i][j] =
          std::copysign(std::min(std::abs(v), 3 * std::min(std::abs(d0), std::abs(d1))), d0);
    }
  }
}

ArmSample ArmSpline::at(double t) const {
  // At rest (ArmSample's zero velocity and acceleration; Eigen's {} would leave them
  // uninitialised).
  ArmSample out;
  if (t <= 0 || times_.size() == 1) {
    out.q = positions_.front();
    return out;
  }
  if (t >= times_.back()) {
    out.q = positions_.back();
    return out;
  }
  const auto next = std::upper_bound(times_.begin(), times_.end(), t);
  const auto i = static_cast<std::size_t>(next - times_.begin()) - 1;
  const double h = times_[i + 1] - times_[i], s = (t - times_[i]) / h;
  const JointVector &q0 = positions_[i], &q1 = positions_[i + 1];
  const JointVector m0 = velocities_[i] * h, m1 = velocities_[i + 1] * h;  // per unit s
  const double s2 = s * s, s3 = s2 * s;
  out.q = (2 * s3 - 3 * s2 + 1) * q0 + (s3 - 2 * s2 + s) * m0 + (-2 * s3 + 3 * s2) * q1 +
          (s3 - s2) * m1;
  out.velocity = ((6 * s2 - 6 * s) * q0 + (3 * s2 - 4 * s + 1) * m0 + (-6 * s2 + 6 * s) * q1 +
                  (3 * s2 - 2 * s) * m1) /
                 h;
  out.acceleration =
      ((12 * s - 6) * q0 + (6 * s - 4) * m0 + (-12 * s + 6) * q1 + (6 * s - 2) * m1) / (h * h);
  return out;
}

JointVector ArmSpline::peak_velocity(std::size_t i) const {
  const double h = times_[i + 1] - times_[i];
  const JointVector& v0 = velocities_[i];
  const JointVector& v1 = velocities_[i + 1];
  const JointVector mid = 1.5 * (positions_[i + 1] - positions_[i]) / h - 0.25 * (v0 + v1);
  JointVector peak = v0.cwiseAbs().cwiseMax(v1.cwiseAbs());
  for (Eigen::Index j = 0; j < robot::kArmDof; ++j) {
    // v(s) = a s^2 + b s + v0 through v(0) = v0, v(1/2) = mid, v(1) = v1.
    const double a = 2 * (v0[j] - 2 * mid[j] + v1[j]), b = -3 * v0[j] + 4 * mid[j] - v1[j];
    if (a != 0) {
      const double s = -b / (2 * a);
      if (s > 0 && s < 1) peak[j] = std::max(peak[j], std::abs((a * s + b) * s + v0[j]));
    }
  }
  return peak;
}

}  // namespace slamm::hardware
