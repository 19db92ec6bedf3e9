// The convex primitives that collision checking works on: a core (point, segment, box or
// cylinder) dilated by a radius. Spheres and capsules are a point or a segment dilated, which
// is what makes their distances exact and cheap (distance between cores minus the radii); the
// robot's links are almost all capsules. Everything is placed by `pose` in one frame (the
// planner uses the robot's base frame).
#pragma once

#include <Eigen/Geometry>

namespace slamm::planning {

struct Convex {
  enum class Core { point, segment, box, cylinder };
  Core core = Core::point;
  // segment: (0, 0, half length) along the core frame's z; box: half edge lengths;
  // cylinder: (radius, radius, half height), axis along z. Unused for a point.
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
  double radius = 0;  // dilation: the shape is every point within `radius` of the core
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // core frame (its centre)
};

Convex make_sphere(const Eigen::Vector3d& centre, double radius);
// The points within `radius` of the segment a-b (a == b gives a sphere).
Convex make_capsule(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius);
Convex make_box(const Eigen::Isometry3d& centre_pose, const Eigen::Vector3d& size);
Convex make_cylinder(const Eigen::Isometry3d& centre_pose, double radius, double height);

// The shape moved by T (pose' = T * pose).
Convex transformed(const Eigen::Isometry3d& T, const Convex& c);

// The core's point farthest along `direction` (need not be unit), in the pose's frame.
Eigen::Vector3d core_support(const Convex& c, const Eigen::Vector3d& direction);
// The shape's (core + radius) farthest point along a unit `direction`.
Eigen::Vector3d support(const Convex& c, const Eigen::Vector3d& unit_direction);

// The segment of a point or segment core (a == b for a point), in the pose's frame.
struct Segment {
  Eigen::Vector3d a, b;
};
Segment core_segment(const Convex& c);

// Axis-aligned bounds of the whole shape, for the broad phase.
struct Aabb {
  Eigen::Vector3d lo, hi;
};
Aabb bounds(const Convex& c);
// True when the boxes are farther apart than `gap` along some axis (plain loops: this runs
// hundreds of times per collision check).
inline bool separated(const Aabb& a, const Aabb& b, double gap) {
  for (int i = 0; i < 3; ++i) {
    if (a.lo[i] - b.hi[i] > gap || b.lo[i] - a.hi[i] > gap) return true;
  }
  return false;
}
// The smallest box holding both.
inline Aabb merged(const Aabb& a, const Aabb& b) {
  return {a.lo.cwiseMin(b.lo), a.hi.cwiseMax(b.hi)};
}

}  // namespace slamm::planning
