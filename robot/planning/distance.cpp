#include "robot/planning/distance.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <limits>

namespace slamm::planning {
namespace {

bool round_core(const Convex& c) {
  return c.core == Convex::Core::point || c.core == Convex::Core::segment;
}

// Distance from a point (world) to a box core.
double point_box_distance(const Eigen::Vector3d& p, const Convex& box) {
  const Eigen::Vector3d local = box.pose.inverse() * p;
  return (local.cwiseAbs() - box.half).cwiseMax(0.0).norm();
}

// A GJK simplex of 1-4 points of the Minkowski difference, on the stack.
struct Simplex {
  std::array<Eigen::Vector3d, 4> p;
  int size = 0;
};

// Closest point to the origin of the hull of the simplex, by trying every subset: the answer
// lies in the relative interior of one face, whose affine projection of the origin is then
// feasible (all barycentric weights positive), and no feasible projection is closer. Reduces
// the simplex to that face. Brute force at four points has no case-ordering rules to get wrong
// (the same approach as robot/sim/shape_geometry's boolean GJK).
Eigen::Vector3d closest_on_simplex(Simplex& s) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_point = s.p[0];
  unsigned best_mask = 1;
  for (unsigned mask = 1; mask < (1u << s.size); ++mask) {
    std::array<Eigen::Vector3d, 4> q;
    q.fill(Eigen::Vector3d::Zero());  // only q[0..k) is read; zeroed for the compiler's sake
    int k = 0;
    for (int i = 0; i < s.size; ++i) {
      if (mask & (1u << i)) q[static_cast<std::size_t>(k++)] = s.p[static_cast<std::size_t>(i)];
    }
    Eigen::Vector3d point = q[0];
    if (k > 1) {
      using Edges = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3>;
      using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;
      using Weights = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1>;
      Edges e(3, k - 1);
      for (int i = 1; i < k; ++i) e.col(i - 1) = q[static_cast<std::size_t>(i)] - q[0];
      const Gram g = e.transpose() * e;
      const Eigen::FullPivLU<Gram> lu(g);
      if (lu.rank() < k - 1) continue;  // degenerate face: a smaller subset covers it
      const Weights mu = lu.solve(Weights(-e.transpose() * q[0]));
      if ((mu.array() <= 0).any() || mu.sum() >= 1) continue;  // projection outside the face
      point = q[0] + e * mu;
    }
    if (const double d2 = point.squaredNorm(); d2 < best) {
      best = d2;
      best_point = point;
      best_mask = mask;
    }
  }
  Simplex kept;
  for (int i = 0; i < s.size; ++i) {
    if (best_mask & (1u << i))
      kept.p[static_cast<std::size_t>(kept.size++)] = s.p[static_cast<std::size_t>(i)];
  }
  s = kept;
  return best_point;
}

}  // namespace

double segment_segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  constexpr double kTiny = 1e-18;
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= kTiny && e <= kTiny) return r.norm();
  if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; 0 when parallel: any s, pick 0
      s = denom > kTiny ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return ((p0 + d1 * s) - (q0 + d2 * t)).norm();
}

double gjk_core_distance(const Convex& a, const Convex& b, double tolerance) {
  const auto support_ab = [&](const Eigen::Vector3d& d) {
    return Eigen::Vector3d(core_support(a, d) - core_support(b, -d));
  };
  Eigen::Vector3d v = a.pose.translation() - b.pose.translation();
  if (v.squaredNorm() == 0) v = Eigen::Vector3d::UnitX();
  Simplex s;
  s.p[0] = support_ab(v);
  s.size = 1;
  v = s.p[0];
  for (int iteration = 0; iteration < 128; ++iteration) {
    const double vv = v.squaredNorm();
    if (vv <= tolerance * tolerance) return 0;
    const Eigen::Vector3d w = support_ab(-v);
    // |v| - (v.w)/|v| bounds the error of |v| as the distance (the support plane through w is
    // a lower bound): stop once it is within tolerance.
    if (vv - v.dot(w) <= tolerance * std::sqrt(vv)) return std::sqrt(vv);
    s.p[static_cast<std::size_t>(s.size++)] = w;
    const Eigen::Vector3d next = closest_on_simplex(s);
    if (s.size == 4) return 0;  // the origin is inside a tetrahedron of A - B
    if (next.squaredNorm() >= vv) return std::sqrt(vv);  // no progress: converged numerically
    v = next;
  }
  return v.norm();
}

double distance(const Convex& a, const Convex& b) {
  const double radii = a.radius + b.radius;
  if (round_core(a) && round_core(b)) {
    const Segment sa = core_segment(a), sb = core_segment(b);
    return segment_segment_distance(sa.a, sa.b, sb.a, sb.b) - radii;
  }
  if (a.core == Convex::Core::point && b.core == Convex::Core::box)
    return point_box_distance(a.pose.translation(), b) - radii;
  if (b.core == Convex::Core::point && a.core == Convex::Core::box)
    return point_box_distance(b.pose.translation(), a) - radii;
  return gjk_core_distance(a, b) - radii;
}

}  // namespace slamm::planning
