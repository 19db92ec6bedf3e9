// The normal equations of one ICP+RGB step, summed from the GPU's per-workgroup partials (or
// the CPU reference), and their 6x6 solve.
#pragma once

#include <Eigen/Core>

#include <optional>
#include <span>

#include "host/core/pose.h"
#include "icp_push.h"

namespace slamm {

struct IcpSystem {
  Eigen::Matrix<double, 6, 6> jtj = Eigen::Matrix<double, 6, 6>::Zero();
  Vector6d jtr = Vector6d::Zero();
  double error = 0;      // weighted sum of squared scaled residuals
  double inliers = 0;    // geometric pairs

  // Adds rows of SLAMM_ICP_TERMS floats (upper triangle of J^T J, J^T r, error, count).
  void add_partials(std::span<const float> rows);
  // The Gauss-Newton step xi (T <- exp(xi) T) of (J^T J + damping * inliers * I) xi = -J^T r,
  // or nothing when that system is singular.
  std::optional<Vector6d> solve(double damping = 0) const;
  // Smallest eigenvalue of J^T J per inlier: how well the geometry constrains all six DOF.
  double min_eigenvalue_per_inlier() const;
};

}  // namespace slamm
