// Exact distances between the convex primitives of convex.h. Round shapes are cores dilated by
// a radius, so every distance is (distance between the cores) - (sum of radii): closed forms
// for point and segment cores (sphere, capsule - all of the robot's arm links), GJK for
// boxes and cylinders. A positive result is the true Euclidean gap; zero or negative means the
// shapes overlap, and then its magnitude is not a penetration depth.
#pragma once

#include <Eigen/Core>

#include "robot/planning/convex.h"

namespace slamm::planning {

// Closest distance between the segments p0-p1 and q0-q1 (Ericson, Real-Time Collision
// Detection, 5.1.9; degenerate segments are points).
double segment_segment_distance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                                const Eigen::Vector3d& q0, const Eigen::Vector3d& q1);

// Distance between the cores of two shapes (0 when they intersect), by GJK on their support
// functions: exact for boxes and segments (polytopes, finite convergence), to `tolerance` for
// cylinders (curved: GJK converges linearly there).
double gjk_core_distance(const Convex& a, const Convex& b, double tolerance = 1e-7);

// Signed gap between two shapes (see the header comment), choosing the cheapest exact method.
double distance(const Convex& a, const Convex& b);

}  // namespace slamm::planning
