#include "host/objects/contour_alignment.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

namespace slamm::objects {
namespace {

// Signed distance (pixels) to the mask's boundary in a region of the image: negative inside,
// positive outside, zero on the pixel edges between the two (a boundary pixel's centre reads
// -0.5 inside, +0.5 outside).
class SignedDistance {
 public:
  SignedDistance(const cv::Mat1b& mask, const cv::Rect& roi) : roi_(roi) {
    cv::Mat1b inside;
    cv::compare(mask(roi), 0, inside, cv::CMP_NE);
    cv::Mat1f to_inside, to_outside;
    cv::distanceTransform(~inside, to_inside, cv::DIST_L2, cv::DIST_MASK_5);
    cv::distanceTransform(inside, to_outside, cv::DIST_L2, cv::DIST_MASK_5);
    // Outside: to_inside - 0.5; inside: 0.5 - to_outside (each distance is 0 on the other side).
    sdt_ = to_inside - to_outside - 0.5f;
    cv::add(sdt_, cv::Scalar(1.0), sdt_, inside);
  }

  // Bilinear value and gradient at image pixel coordinates (x, y); false outside the region.
  bool sample(double x, double y, double& value, Eigen::Vector2d& gradient) const {
    const double u = x - roi_.x, v = y - roi_.y;
    if (u < 1 || v < 1 || u >= sdt_.cols - 2 || v >= sdt_.rows - 2) return false;
    value = at(u, v);
    gradient = {0.5 * (at(u + 1, v) - at(u - 1, v)), 0.5 * (at(u, v + 1) - at(u, v - 1))};
    return true;
  }

 private:
  double at(double u, double v) const {
    const int x0 = static_cast<int>(std::floor(u)), y0 = static_cast<int>(std::floor(v));
    const double fx = u - x0, fy = v - y0;
    const double a = sdt_(y0, x0), b = sdt_(y0, x0 + 1), c = sdt_(y0 + 1, x0), d = sdt_(y0 + 1, x0 + 1);
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
  }

  cv::Rect roi_;
  cv::Mat1f sdt_;
};

double huber(double r, double h) { return std::abs(r) <= h ? 0.5 * r * r : h * (std::abs(r) - 0.5 * h); }

// The planar motion with parameters (a, b, phi): translation a e1 + b e2 in the plane, turn
// phi / radius about the normal through the pivot (phi in metres, so that all three share a
// scale for the damping).
struct PlanarMotion {
  Eigen::Vector3d e1, e2, n, pivot;
  double radius = 1;

  Eigen::Matrix3d rotation(double phi) const { return Eigen::AngleAxisd(phi / radius, n).toRotationMatrix(); }
  Pose pose(const Eigen::Vector3d& p) const {
    Pose out = Pose::Identity();
    out.linear() = rotation(p.z());
    out.translation() = pivot - out.linear() * pivot + p.x() * e1 + p.y() * e2;
    return out;
  }
};

}  // namespace

ContourAlignment align_contour(const std::vector<Eigen::Vector3d>& outline_world, const cv::Mat1b& observed,
                               const cv::Mat1b& exclude, const Intrinsics& k, const Pose& world_from_camera,
                               const discovery::SupportPlane& table, const ContourAlignmentParams& params) {
  ContourAlignment out;
  const Pose camera_from_world = world_from_camera.inverse();
  const double fx = k.fx, fy = k.fy, cx = k.cx, cy = k.cy;
  auto project = [&](const Eigen::Vector3d& x, Eigen::Vector3d& pc) {
    pc = camera_from_world * x;
    return Eigen::Vector2d(fx * pc.x() / pc.z() + cx, fy * pc.y() / pc.z() + cy);
  };
  const cv::Rect image(0, 0, observed.cols, observed.rows);
  if (cv::countNonZero(observed) == 0) {
    out.failure = "no object pixels";
    return out;
  }
  // The region: the observed pixels and the projected outline, with room to search.
  cv::Rect roi = cv::boundingRect(observed);
  for (const Eigen::Vector3d& x : outline_world) {
    Eigen::Vector3d pc;
    const Eigen::Vector2d uv = project(x, pc);
    if (pc.z() > 0 && image.contains(cv::Point(static_cast<int>(uv.x()), static_cast<int>(uv.y()))))
      roi |= cv::Rect(static_cast<int>(uv.x()), static_cast<int>(uv.y()), 1, 1);
  }
  const int pad = static_cast<int>(std::ceil(params.max_residual_px)) + 4;
  roi = cv::Rect(roi.x - pad, roi.y - pad, roi.width + 2 * pad, roi.height + 2 * pad) & image;
  const SignedDistance sdt(observed, roi);
  cv::Mat1b hidden;  // excluded pixels and the image's border, grown by the margin
  if (!exclude.empty()) {
    cv::dilate(exclude(roi) != 0, hidden,
               cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * params.exclude_margin_px + 1,
                                                                     2 * params.exclude_margin_px + 1)));
  } else {
    hidden = cv::Mat1b(roi.size(), std::uint8_t{0});
  }
  const int m = params.exclude_margin_px;
  auto usable = [&](const Eigen::Vector2d& uv) {
    const int x = static_cast<int>(std::lround(uv.x())), y = static_cast<int>(std::lround(uv.y()));
    if (x < m || y < m || x >= image.width - m || y >= image.height - m) return false;  // cut by the border
    if (!roi.contains(cv::Point(x, y))) return false;
    return hidden(y - roi.y, x - roi.x) == 0;
  };

  // Outline points whose projection is usable and near the observed boundary: the rest are
  // outline the live frame cannot show (behind the hand, cut by the image's border) or the
  // outline of the model's speckle, and would only pull.
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& x : outline_world) {
    Eigen::Vector3d pc;
    const Eigen::Vector2d uv = project(x, pc);
    double r;
    Eigen::Vector2d g;
    if (pc.z() <= 0 || !usable(uv) || !sdt.sample(uv.x(), uv.y(), r, g)) continue;
    if (std::abs(r + 0.5) <= params.max_residual_px) points.push_back(x);
  }
  out.points = static_cast<int>(points.size());
  if (out.points < params.min_points) {
    out.failure = fmt::format("{} outline points (fewer than {})", out.points, params.min_points);
    return out;
  }

  PlanarMotion motion;
  motion.n = table.normal.normalized();
  motion.e1 = motion.n.unitOrthogonal();
  motion.e2 = motion.n.cross(motion.e1);
  motion.pivot = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& x : points) motion.pivot += x;
  motion.pivot /= static_cast<double>(points.size());
  double radius = 0;
  for (const Eigen::Vector3d& x : points) radius += (x - motion.pivot).norm();
  motion.radius = std::max(0.01, radius / static_cast<double>(points.size()));

  const Eigen::Matrix3d r_cw = camera_from_world.linear();
  // The mean Huber cost at p, and optionally the normal equations there. An outline pixel's
  // centre sits half a pixel inside the outline: its residual is the observed boundary's
  // signed distance plus 0.5.
  auto evaluate = [&](const Eigen::Vector3d& p, Eigen::Matrix3d* h, Eigen::Vector3d* b) {
    const Pose c = motion.pose(p);
    const Eigen::Matrix3d rot = c.linear();
    double cost = 0;
    int used = 0;
    if (h) h->setZero();
    if (b) b->setZero();
    for (const Eigen::Vector3d& x0 : points) {
      const Eigen::Vector3d x = c * x0;
      Eigen::Vector3d pc;
      const Eigen::Vector2d uv = project(x, pc);
      double r;
      Eigen::Vector2d g;
      if (pc.z() <= 0 || !sdt.sample(uv.x(), uv.y(), r, g)) {
        cost += huber(params.max_residual_px, params.huber_px);  // left the region: as far as allowed
        ++used;
        continue;
      }
      r += 0.5;
      cost += huber(r, params.huber_px);
      ++used;
      if (!h) continue;
      Eigen::Matrix<double, 2, 3> du_dpc;
      du_dpc << fx / pc.z(), 0, -fx * pc.x() / (pc.z() * pc.z()), 0, fy / pc.z(), -fy * pc.y() / (pc.z() * pc.z());
      Eigen::Matrix3d dx_dp;
      dx_dp.col(0) = motion.e1;
      dx_dp.col(1) = motion.e2;
      dx_dp.col(2) = motion.n.cross(rot * (x0 - motion.pivot)) / motion.radius;
      const Eigen::RowVector3d j = g.transpose() * du_dpc * r_cw * dx_dp;
      const double w = std::abs(r) <= params.huber_px ? 1.0 : params.huber_px / std::abs(r);
      *h += w * j.transpose() * j;
      *b += w * j.transpose() * r;
    }
    return cost / std::max(1, used);
  };
  auto as_px = [](double cost) { return std::sqrt(2 * cost); };

  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Eigen::Matrix3d h;
  Eigen::Vector3d b;
  double cost = evaluate(p, &h, &b);
  const double cost_before = cost;
  for (int it = 0; it < params.iterations; ++it) {
    // Damped: a round outline does not fix the turn, a straight one not the slide along it.
    const Eigen::Matrix3d damped = h + Eigen::Matrix3d::Identity() * (1e-3 * h.trace() / 3 + 1e-9);
    const Eigen::Vector3d step = -damped.ldlt().solve(b);
    Eigen::Matrix3d h_next;
    Eigen::Vector3d b_next;
    const double next = evaluate(p + step, &h_next, &b_next);
    if (!(next < cost)) break;
    p += step;
    cost = next;
    h = h_next;
    b = b_next;
    if (step.norm() < 1e-5) break;
  }
  out.residual_before_px = as_px(cost_before);
  out.residual_after_px = as_px(cost);
  out.correction = motion.pose(p);
  const double shift = std::hypot(p.x(), p.y());
  const double turn_deg = std::abs(p.z() / motion.radius) * 180 / std::numbers::pi;
  if (shift > params.max_translation || turn_deg > params.max_rotation_deg) {
    out.failure = fmt::format("a correction of {:.1f} mm, {:.1f} deg is no refinement", shift * 1e3, turn_deg);
  } else if (out.residual_before_px <= params.agree_px || !(cost < (1 - params.min_improvement) * cost_before)) {
    out.failure = fmt::format("the outline already agrees ({:.2f} px, {:.2f} after alignment)", out.residual_before_px,
                              out.residual_after_px);
  } else {
    out.applied = true;
  }
  if (!out.applied) out.correction = Pose::Identity();
  return out;
}

}  // namespace slamm::objects
