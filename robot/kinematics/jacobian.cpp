#include "robot/kinematics/jacobian.h"

#include <array>

namespace slamm::robot {

Eigen::Isometry3d tool_pose_and_jacobian(const ArmModel& arm, const JointVector& q,
                                         const Eigen::Isometry3d& tool, Jacobian& jacobian) {
  std::array<Eigen::Vector3d, kArmDof> axis_world, origin_world;
  Eigen::Isometry3d t = arm.mount;
  for (int i = 0; i < kArmDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    t = t * arm.origins[k];  // the joint frame: its axis and origin do not move with q_i
    axis_world[k] = t.linear() * arm.axes[k];
    origin_world[k] = t.translation();
    t = t * Eigen::AngleAxisd(q[i], arm.axes[k]);
  }
  const Eigen::Isometry3d pose = t * tool;
  for (int i = 0; i < kArmDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    jacobian.col(i).head<3>() = axis_world[k].cross(pose.translation() - origin_world[k]);
    jacobian.col(i).tail<3>() = axis_world[k];
  }
  return pose;
}

Jacobian geometric_jacobian(const ArmModel& arm, const JointVector& q,
                            const Eigen::Isometry3d& tool) {
  Jacobian j;
  tool_pose_and_jacobian(arm, q, tool, j);
  return j;
}

}  // namespace slamm::robot
