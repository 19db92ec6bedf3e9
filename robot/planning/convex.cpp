#include "robot/planning/convex.h"

#include <algorithm>
#include <cmath>

namespace slamm::planning {
namespace {

double sign_or_plus(double x) { return x < 0 ? -1.0 : 1.0; }

}  // namespace

Convex make_sphere(const Eigen::Vector3d& centre, double radius) {
  Convex c;
  c.core = Convex::Core::point;
  c.radius = radius;
  c.pose.translation() = centre;
  return c;
}

Convex make_capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius) {
  const Eigen::Vector3d axis = b - a;
  const double length = axis.norm();
  if (length == 0) return make_sphere(a, radius);
  Convex c;
  c.core = Convex::Core::segment;
  c.half = Eigen::Vector3d(0, 0, length / 2);
  c.radius = radius;
  c.pose.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
  c.pose.translation() = (a + b) / 2;
  return c;
}

Convex make_box(const Eigen::Isometry3d& centre_pose, const Eigen::Vector3d& size) {
  Convex c;
  c.core = Convex::Core::box;
  c.half = size / 2;
  c.pose = centre_pose;
  return c;
}

Convex make_cylinder(const Eigen::Isometry3d& centre_pose, double radius, double height) {
  Convex c;
  c.core = Convex::Core::cylinder;
  c.half = Eigen::Vector3d(radius, radius, height / 2);
  c.pose = centre_pose;
  return c;
}

Convex transformed(const Eigen::Isometry3d& T, const Convex& c) {
  Convex out = c;
  out.pose = T * c.pose;
  return out;
}

Eigen::Vector3d core_support(const Convex& c, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d d = c.pose.linear().transpose() * direction;
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
  switch (c.core) {
    case Convex::Core::point:
      break;
    case Convex::Core::segment:
      local.z() = sign_or_plus(d.z()) * c.half.z();
      break;
    case Convex::Core::box:
      local = Eigen::Vector3d(sign_or_plus(d.x()) * c.half.x(), sign_or_plus(d.y()) * c.half.y(),
                              sign_or_plus(d.z()) * c.half.z());
      break;
    case Convex::Core::cylinder: {
      const double radial = std::hypot(d.x(), d.y());
      const double k = radial > 0 ? c.half.x() / radial : 0.0;
      local = Eigen::Vector3d(d.x() * k, d.y() * k, sign_or_plus(d.z()) * c.half.z());
      break;
    }
  }
  return c.pose * local;
}

Eigen::Vector3d support(const Convex& c, const Eigen::Vector3d& unit_direction) {
  return core_support(c, unit_direction) + c.radius * unit_direction;
}

Segment core_segment(const Convex& c) {
  const Eigen::Vector3d h = c.pose.linear().col(2) * c.half.z();
  const Eigen::Vector3d m = c.pose.translation();
  if (c.core == Convex::Core::point) return {m, m};
  return {m - h, m + h};
}

Aabb bounds(const Convex& c) {
  // Closed forms per core (each world axis i): a segment's end points; a box's |R| * half; a
  // cylinder's h |u_i| + r sqrt(1 - u_i^2) for its axis u.
  const Eigen::Matrix3d& R = c.pose.linear();
  const Eigen::Vector3d& m = c.pose.translation();
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();
  switch (c.core) {
    case Convex::Core::point:
      break;
    case Convex::Core::segment:
      extent = R.col(2).cwiseAbs() * c.half.z();
      break;
    case Convex::Core::box:
      extent = R.cwiseAbs() * c.half;
      break;
    case Convex::Core::cylinder:
      for (int i = 0; i < 3; ++i) {
        const double u = R(i, 2);
        extent[i] = c.half.z() * std::abs(u) + c.half.x() * std::sqrt(std::max(0.0, 1 - u * u));
      }
      break;
  }
  extent.array() += c.radius;
  return {m - extent, m + extent};
}

}  // namespace slamm::planning
