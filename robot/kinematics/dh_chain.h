// The arm as the published standard-DH chain (Ju, Yang, Ma 2014; baxter.md section 3): an
// independent second model of the same kinematics, to cross-check the URDF chain.
#pragma once

#include <Eigen/Geometry>
#include <array>

#include "robot/kinematics/robot_model.h"

namespace slamm::robot {

// A = Rz(q + theta_offset) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d dh_transform(const DhRow& row, double q);
// DH frames 1..7 in the base frame; frame i is fixed to link i, and joint i+1 turns about its z.
std::array<Eigen::Isometry3d, kArmDof> dh_frames(const DhChain& chain, const JointVector& q);
// DH frame 7: the pose of chain.tool.
Eigen::Isometry3d dh_tool_pose(const DhChain& chain, const JointVector& q);

}  // namespace slamm::robot
