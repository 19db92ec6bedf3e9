// Rigid transforms (SE(3)) on the host, in double precision. Naming: T_a_b maps points from
// frame b into frame a (T_world_camera = camera-to-world, the data sets' convention).
#pragma once

#include <Eigen/Geometry>
#include <glm/mat4x4.hpp>

#include <string>

namespace slamm {

using Pose = Eigen::Isometry3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// Why a 4x4 matrix is not a rigid transform ("" when it is): non-finite entries, a last row
// other than 0 0 0 1, or a rotation block that is not orthonormal with determinant +1 within
// `tolerance` (7-Scenes poses, from KinectFusion tracking, are off orthonormal by ~1.6e-4).
std::string rigidity_problem(const Eigen::Matrix4d& m, double tolerance = 1e-3);

// The nearest rotation (SVD) with the same translation: removes text-file rounding.
Pose orthonormalized(const Eigen::Matrix4d& m);
// The same for a pose that came out of arithmetic. Isometry3d's inverse() is the transpose,
// so a rotation that is off orthonormal by E does not cancel in A * (A.inverse() * B): the
// result is off by about 3E. A tracker that feeds each estimate back as the next reference
// triples the error every frame; re-projecting its outputs keeps it at rounding level.
inline Pose orthonormalized(const Pose& pose) { return orthonormalized(pose.matrix()); }

// Exponential map of a twist (v, w) - translation first, rotation second - to a pose.
Pose exp_se3(const Vector6d& twist);

// Rotation angle of a pose in radians, in [0, pi], and in degrees.
double rotation_angle(const Pose& pose);
double rotation_degrees(const Pose& pose);

// Column-major float matrix for shaders (GLSL mat4 layout).
glm::mat4 to_glm(const Pose& pose);

}  // namespace slamm
