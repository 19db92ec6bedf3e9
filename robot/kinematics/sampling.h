// Joint-space helpers: limits and uniform random configurations (IK restarts, the IK
// benchmark's reachable targets, tests).
#pragma once

#include <random>

#include "robot/kinematics/robot_model.h"

namespace slamm::robot {

// Uniform within [lower, upper] per joint.
JointVector random_configuration(const ArmModel& arm, std::mt19937& rng);
JointVector clamp_to_limits(const ArmModel& arm, const JointVector& q);
bool within_limits(const ArmModel& arm, const JointVector& q);

}  // namespace slamm::robot
