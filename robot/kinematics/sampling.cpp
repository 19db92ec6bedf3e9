#include "robot/kinematics/sampling.h"

namespace slamm::robot {

JointVector random_configuration(const ArmModel& arm, std::mt19937& rng) {
  JointVector q;
  for (int i = 0; i < kArmDof; ++i)
    q[i] = std::uniform_real_distribution<double>(arm.lower[i], arm.upper[i])(rng);
  return q;
}

JointVector clamp_to_limits(const ArmModel& arm, const JointVector& q) {
  return q.cwiseMax(arm.lower).cwiseMin(arm.upper);
}

bool within_limits(const ArmModel& arm, const JointVector& q) {
  return (q.array() >= arm.lower.array()).all() && (q.array() <= arm.upper.array()).all();
}

}  // namespace slamm::robot
