// Rigid-transform helpers shared by the description loader, the kinematic chains and IK.
#pragma once

#include <Eigen/Geometry>

namespace slamm::robot {

// URDF's rpy: fixed-axis roll about x, then pitch about y, then yaw about z, i.e.
// R = Rz(yaw) * Ry(pitch) * Rx(roll).
Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy);

// URDF <origin xyz rpy>: translation, then the rpy rotation.
Eigen::Isometry3d origin_transform(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

// The rotation vector (axis * angle, angle in [0, pi]) that turns `current` into `target`,
// expressed in the frame both are given in: target = exp([w]x) * current.
Eigen::Vector3d rotation_error(const Eigen::Matrix3d& target, const Eigen::Matrix3d& current);

// Angle in [0, pi] of the rotation between two orientations.
double rotation_distance(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b);

}  // namespace slamm::robot
