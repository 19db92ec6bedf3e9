// The geometric Jacobian of an arm's tool frame, from the URDF chain.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "robot/kinematics/robot_model.h"

namespace slamm::robot {

// Rows 0-2: linear velocity of the tool origin; rows 3-5: angular velocity; both in the
// base frame, per unit joint velocity.
using Jacobian = Eigen::Matrix<double, 6, kArmDof>;

Jacobian geometric_jacobian(const ArmModel& arm, const JointVector& q,
                            const Eigen::Isometry3d& tool);
// The tool pose and the Jacobian from one pass down the chain (IK's inner loop needs both).
Eigen::Isometry3d tool_pose_and_jacobian(const ArmModel& arm, const JointVector& q,
                                         const Eigen::Isometry3d& tool, Jacobian& jacobian);

}  // namespace slamm::robot
