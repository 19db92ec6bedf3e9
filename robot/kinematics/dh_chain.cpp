#include "robot/kinematics/dh_chain.h"

#include <cmath>

namespace slamm::robot {

Eigen::Isometry3d dh_transform(const DhRow& row, double q) {
  const double th = q + row.theta_offset;
  const double ct = std::cos(th), st = std::sin(th), ca = std::cos(row.alpha),
               sa = std::sin(row.alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, row.a * ct,  //
      st, ct * ca, -ct * sa, row.a * st,   //
      0, sa, ca, row.d,                    //
      0, 0, 0, 1;
  return Eigen::Isometry3d(m);
}

std::array<Eigen::Isometry3d, kArmDof> dh_frames(const DhChain& chain, const JointVector& q) {
  std::array<Eigen::Isometry3d, kArmDof> frames;
  Eigen::Isometry3d t = chain.base;
  for (int i = 0; i < kArmDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    t = t * dh_transform(chain.rows[k], q[i]);
    frames[k] = t;
  }
  return frames;
}

Eigen::Isometry3d dh_tool_pose(const DhChain& chain, const JointVector& q) {
  return dh_frames(chain, q).back();
}

}  // namespace slamm::robot
