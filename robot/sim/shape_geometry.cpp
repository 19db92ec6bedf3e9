#include "robot/sim/shape_geometry.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace slamm::sim {
namespace {

constexpr double kPi = std::numbers::pi;

double sign_or_plus(double x) { return x < 0 ? -1.0 : 1.0; }

// Support point in the shape's own frame.
Eigen::Vector3d local_support(const Shape& s, const Eigen::Vector3d& d) {
  switch (s.kind) {
    case ShapeKind::kBox:
      return {sign_or_plus(d.x()) * s.extents.x() / 2, sign_or_plus(d.y()) * s.extents.y() / 2,
              sign_or_plus(d.z()) * s.extents.z() / 2};
    case ShapeKind::kSphere: {
      const double n = d.norm();
      return n > 0 ? Eigen::Vector3d(d * (s.radius / n)) : Eigen::Vector3d::Zero();
    }
    case ShapeKind::kCylinder: {
      const double radial = std::hypot(d.x(), d.y());
      const double k = radial > 0 ? s.radius / radial : 0.0;
      return {d.x() * k, d.y() * k, sign_or_plus(d.z()) * s.length / 2};
    }
    case ShapeKind::kCapsule: {
      const double n = d.norm();
      const Eigen::Vector3d cap =
          n > 0 ? Eigen::Vector3d(d * (s.radius / n)) : Eigen::Vector3d::Zero();
      return cap + Eigen::Vector3d(0, 0, sign_or_plus(d.z()) * (s.length / 2 - s.radius));
    }
  }
  return Eigen::Vector3d::Zero();
}

// The shape eroded by `margin` on every side (exact for round shapes, a box's faces move in).
Shape shrunk(Shape s, double margin) {
  s.extents = (s.extents.array() - 2 * margin).max(0.0).matrix();
  s.radius = std::max(0.0, s.radius - margin);
  s.length = std::max(0.0, s.length - 2 * margin);
  if (s.kind == ShapeKind::kCapsule) s.length = std::max(s.length, 2 * s.radius);
  return s;
}

// Closest point to the origin of the convex hull of `w` (1..4 points), by trying every subset:
// the answer lies in the relative interior of one face, whose affine projection is then feasible
// (all barycentric weights positive), and no feasible projection is closer. Keeps that face's
// points in `w`. Brute force is fine at four points and has no degenerate-case ordering rules.
Eigen::Vector3d closest_on_simplex(std::vector<Eigen::Vector3d>& w) {
  const int n = static_cast<int>(w.size());
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_point = w[0];
  unsigned best_mask = 1;
  for (unsigned mask = 1; mask < (1u << n); ++mask) {
    // Zero-initialised: GCC's -O3 cannot see that mask != 0 always writes p[0].
    std::array<Eigen::Vector3d, 4> p{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                     Eigen::Vector3d::Zero()};
    int k = 0;
    for (int i = 0; i < n; ++i) {
      if (mask & (1u << i)) p[static_cast<std::size_t>(k++)] = w[static_cast<std::size_t>(i)];
    }
    Eigen::Vector3d point = p[0];
    if (k > 1) {
      // Fixed maximum sizes keep these on the stack: this runs for every pair of parts.
      using Edges = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3>;
      using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
      using Weights = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
      Edges e(3, k - 1);
      for (int i = 1; i < k; ++i) e.col(i - 1) = p[static_cast<std::size_t>(i)] - p[0];
      const Gram g = e.transpose() * e;
      const Eigen::FullPivLU<Gram> lu(g);
      if (lu.rank() < k - 1) continue;  // degenerate face: a smaller subset covers it
      const Weights mu = lu.solve(Weights(-e.transpose() * p[0]));
      if ((mu.array() <= 0).any() || mu.sum() >= 1) continue;  // projection outside the face
      point = p[0] + e * mu;
    }
    const double d2 = point.squaredNorm();
    if (d2 < best) {
      best = d2;
      best_point = point;
      best_mask = mask;
    }
  }
  std::vector<Eigen::Vector3d> kept;
  for (int i = 0; i < n; ++i) {
    if (best_mask & (1u << i)) kept.push_back(w[static_cast<std::size_t>(i)]);
  }
  w = std::move(kept);
  return best_point;
}

}  // namespace

double volume(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::kBox:
      return s.extents.prod();
    case ShapeKind::kSphere:
      return 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius;
    case ShapeKind::kCylinder:
      return kPi * s.radius * s.radius * s.length;
    case ShapeKind::kCapsule:
      return kPi * s.radius * s.radius * (s.length - 2 * s.radius) +
             4.0 / 3.0 * kPi * s.radius * s.radius * s.radius;
  }
  return 0;
}

Eigen::Vector3d support_point(const Shape& shape, const Pose& T_world_shape,
                              const Eigen::Vector3d& direction) {
  const Eigen::Vector3d local = T_world_shape.linear().transpose() * direction;
  return T_world_shape * local_support(shape, local);
}

double lowest_z(const SceneObject& object, const Pose& T_world_object) {
  double z = std::numeric_limits<double>::infinity();
  for (const Part& part : object.parts) {
    const Pose T_world_part = T_world_object * part.T_object_part;
    z = std::min(z, support_point(part.shape, T_world_part, -Eigen::Vector3d::UnitZ()).z());
  }
  return z;
}

bool shapes_intersect(const Shape& a, const Pose& T_world_a, const Shape& b, const Pose& T_world_b,
                      double tolerance) {
  const Shape sa = shrunk(a, tolerance / 2);
  const Shape sb = shrunk(b, tolerance / 2);
  // Support of the Minkowski difference A - B: the shapes intersect iff it contains the origin.
  auto support = [&](const Eigen::Vector3d& d) {
    return Eigen::Vector3d(support_point(sa, T_world_a, d) - support_point(sb, T_world_b, -d));
  };
  Eigen::Vector3d v = T_world_a.translation() - T_world_b.translation();
  if (v.squaredNorm() == 0) v = Eigen::Vector3d::UnitX();
  std::vector<Eigen::Vector3d> simplex{support(v)};
  v = simplex[0];
  // Boolean GJK: stop as soon as a separating plane is found (the support point towards the
  // origin does not pass it), or the simplex encloses the origin. Curved shapes converge only
  // linearly, so a step that no longer brings v closer (below a nanometre) counts as touching.
  constexpr double kNanometre = 1e-9;
  for (int iteration = 0; iteration < 200; ++iteration) {
    if (v.norm() <= kNanometre) return true;
    const Eigen::Vector3d w = support(-v);
    if (w.dot(v) > 0) return false;  // the plane normal to v through w separates A - B from 0
    simplex.push_back(w);
    const double before = v.norm();
    v = closest_on_simplex(simplex);
    if (simplex.size() == 4) return true;  // the origin lies inside a tetrahedron of A - B
    if (v.norm() > before - kNanometre) return true;
  }
  return true;  // not converged: within numerical reach of touching; be strict
}

std::vector<PlacedBox> table_boxes(const Table& table) {
  // Legs are a fixed 5 cm square, inset 5 cm from the corners; the scene never specifies them
  // because nothing touches them.
  constexpr double kLeg = 0.05;
  constexpr double kInset = 0.05;
  std::vector<PlacedBox> boxes;
  Pose top = table.T_world_table;
  top.translate(Eigen::Vector3d(0, 0, -table.thickness / 2));
  boxes.push_back({Eigen::Vector3d(table.size.x(), table.size.y(), table.thickness), top});
  const double leg_height = table.height - table.thickness;
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      Pose leg = table.T_world_table;
      leg.translate(Eigen::Vector3d(sx * (table.size.x() / 2 - kInset),
                                    sy * (table.size.y() / 2 - kInset),
                                    -table.thickness - leg_height / 2));
      boxes.push_back({Eigen::Vector3d(kLeg, kLeg, leg_height), leg});
    }
  }
  return boxes;
}

}  // namespace slamm::sim
