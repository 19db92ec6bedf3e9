#include "host/slam/icp_system.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace slamm {

void IcpSystem::add_partials(std::span<const float> rows) {
  for (std::size_t base = 0; base + SLAMM_ICP_TERMS <= rows.size(); base += SLAMM_ICP_TERMS) {
    std::size_t k = base;
    for (int a = 0; a < 6; ++a) {
      for (int b = a; b < 6; ++b) {
        jtj(a, b) += double{rows[k++]};
      }
    }
    for (int a = 0; a < 6; ++a) jtr(a) += double{rows[k++]};
    error += double{rows[k++]};
    inliers += double{rows[k++]};
  }
  // Mirror the upper triangle (kept in sync on every call; cheap).
  for (int a = 0; a < 6; ++a) {
    for (int b = 0; b < a; ++b) jtj(a, b) = jtj(b, a);
  }
}

std::optional<Vector6d> IcpSystem::solve(double damping) const {
  const Eigen::Matrix<double, 6, 6> a = jtj + damping * inliers * Eigen::Matrix<double, 6, 6>::Identity();
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(a);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return std::nullopt;
  Vector6d xi = ldlt.solve(-jtr);
  if (!xi.allFinite()) return std::nullopt;
  return xi;
}

double IcpSystem::min_eigenvalue_per_inlier() const {
  if (inliers <= 0) return 0;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(jtj, Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(0) / inliers;
}

}  // namespace slamm
