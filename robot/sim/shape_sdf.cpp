#include "robot/sim/shape_sdf.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slamm::sim {
namespace {

double box_sdf(const Eigen::Vector3d& half, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

// A cylinder of radius r along z, from -h to h.
double cylinder_sdf(double r, double h, const Eigen::Vector3d& p) {
  const Eigen::Vector2d d(std::hypot(p.x(), p.y()) - r, std::abs(p.z()) - h);
  return d.cwiseMax(0.0).norm() + std::min(d.maxCoeff(), 0.0);
}

}  // namespace

double signed_distance(const Shape& s, const Eigen::Vector3d& p) {
  switch (s.kind) {
    case ShapeKind::kBox:
      return box_sdf(0.5 * s.extents, p);
    case ShapeKind::kCylinder:
      return cylinder_sdf(s.radius, 0.5 * s.length, p);
    case ShapeKind::kSphere:
      return p.norm() - s.radius;
    case ShapeKind::kCapsule: {
      const double half_segment = std::max(0.0, 0.5 * s.length - s.radius);
      const Eigen::Vector3d axis_point(0, 0, std::clamp(p.z(), -half_segment, half_segment));
      return (p - axis_point).norm() - s.radius;
    }
  }
  return std::numeric_limits<double>::infinity();
}

double signed_distance(const SceneObject& object, const Pose& T_world_object, const Eigen::Vector3d& p_world) {
  double d = std::numeric_limits<double>::infinity();
  for (const Part& part : object.parts) {
    const Pose T_world_part = T_world_object * part.T_object_part;
    d = std::min(d, signed_distance(part.shape, T_world_part.inverse() * p_world));
  }
  return d;
}

}  // namespace slamm::sim
