#include "host/core/circle_fit.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Dense>

namespace slamm {
namespace {

// x^2 + y^2 + D x + E y + F = 0 in least squares, about the points' mean for conditioning.
std::optional<CircleFit> algebraic(const std::vector<Eigen::Vector2d>& points, const Eigen::Vector2d& mean) {
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector2d q = p - mean;
    const Eigen::Vector3d row(q.x(), q.y(), 1.0);
    A += row * row.transpose();
    b -= row * q.squaredNorm();
  }
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::Vector3d x = lu.solve(b);
  CircleFit c;
  c.centre = mean - 0.5 * x.head<2>();
  const double r2 = 0.25 * x.head<2>().squaredNorm() - x.z();
  if (!(r2 > 0)) return std::nullopt;
  c.radius = std::sqrt(r2);
  return c;
}

}  // namespace

std::optional<CircleFit> fit_circle(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 3) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  std::optional<CircleFit> c = algebraic(points, mean);
  if (!c) return std::nullopt;
  // Geometric refinement: residual |p - c| - r, unknowns (cx, cy, r).
  for (int it = 0; it < 20; ++it) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    for (const auto& p : points) {
      const Eigen::Vector2d d = p - c->centre;
      const double n = d.norm();
      if (n < 1e-12) continue;
      const Eigen::Vector3d J(-d.x() / n, -d.y() / n, -1.0);
      const double r = n - c->radius;
      JtJ += J * J.transpose();
      Jtr += J * r;
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(JtJ);
    if (!lu.isInvertible()) break;
    const Eigen::Vector3d step = -lu.solve(Jtr);
    c->centre += step.head<2>();
    c->radius += step.z();
    if (step.norm() < 1e-9 * std::max(1.0, c->radius)) break;
  }
  if (!(c->radius > 0) || !std::isfinite(c->radius)) return std::nullopt;
  double sum = 0;
  std::vector<double> angles;
  angles.reserve(points.size());
  for (const auto& p : points) {
    const Eigen::Vector2d d = p - c->centre;
    sum += (d.norm() - c->radius) * (d.norm() - c->radius);
    angles.push_back(std::atan2(d.y(), d.x()));
  }
  c->rms = std::sqrt(sum / static_cast<double>(points.size()));
  std::sort(angles.begin(), angles.end());
  double gap = angles.front() + 2 * std::numbers::pi - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i) gap = std::max(gap, angles[i] - angles[i - 1]);
  c->arc_deg = 360.0 - gap * 180.0 / std::numbers::pi;
  return c;
}

}  // namespace slamm
