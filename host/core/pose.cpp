#include "host/core/pose.h"

#include <fmt/format.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace slamm {

std::string rigidity_problem(const Eigen::Matrix4d& m, double tolerance) {
  if (!m.allFinite()) return "pose has a non-finite entry (NaN or infinity)";
  if (std::abs(m(3, 0)) > tolerance || std::abs(m(3, 1)) > tolerance || std::abs(m(3, 2)) > tolerance ||
      std::abs(m(3, 3) - 1.0) > tolerance) {
    return "pose's last row is not 0 0 0 1";
  }
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  const double orthogonality = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > tolerance) {
    return fmt::format("pose's rotation is not orthonormal (error {:.2g})", orthogonality);
  }
  if (r.determinant() < 0) return "pose's rotation is a reflection (determinant -1)";
  return "";
}

Pose orthonormalized(const Eigen::Matrix4d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m.topLeftCorner<3, 3>(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0) {
    Eigen::Matrix3d u = svd.matrixU();
    u.col(2) *= -1;
    r = u * svd.matrixV().transpose();
  }
  Pose p = Pose::Identity();
  p.linear() = r;
  p.translation() = m.topRightCorner<3, 1>();
  return p;
}

Pose exp_se3(const Vector6d& twist) {
  const Eigen::Vector3d v = twist.head<3>(), w = twist.tail<3>();
  const double theta = w.norm();
  Eigen::Matrix3d wx;
  wx << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  Eigen::Matrix3d r, jacobian;
  if (theta < 1e-10) {
    r = Eigen::Matrix3d::Identity() + wx;
    jacobian = Eigen::Matrix3d::Identity() + 0.5 * wx;
  } else {
    const double a = std::sin(theta) / theta, b = (1 - std::cos(theta)) / (theta * theta),
                 c = (1 - a) / (theta * theta);
    r = Eigen::Matrix3d::Identity() + a * wx + b * wx * wx;
    jacobian = Eigen::Matrix3d::Identity() + b * wx + c * wx * wx;
  }
  Pose p = Pose::Identity();
  p.linear() = r;
  p.translation() = jacobian * v;
  return p;
}

// atan2 of sin and cos rather than acos of the trace: acos loses all precision at small
// angles, and on slightly non-orthonormal data (7-Scenes poses) the clamped trace reads 0.
double rotation_angle(const Pose& pose) {
  const Eigen::Matrix3d r = pose.linear();
  const Eigen::Vector3d axis(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));
  return std::atan2(0.5 * axis.norm(), 0.5 * (r.trace() - 1.0));
}

double rotation_degrees(const Pose& pose) { return rotation_angle(pose) * 180.0 / std::numbers::pi; }

glm::mat4 to_glm(const Pose& pose) {
  glm::mat4 out(1.0f);
  const Eigen::Matrix4d m = pose.matrix();
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) out[c][r] = static_cast<float>(m(r, c));
  }
  return out;
}

}  // namespace slamm
