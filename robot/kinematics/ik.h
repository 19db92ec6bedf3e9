// Inverse kinematics of one arm: damped least squares on the 6-D pose error (position and
// rotation vector) with the geometric Jacobian, Levenberg-Marquardt damping that grows with
// the error (Sugihara 2011: far from the target it takes cautious steps, near it Gauss-Newton
// ones), every step projected onto the joint limits, and random restarts within the limits
// when an attempt stalls. Deterministic for a given seed.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>

#include "robot/kinematics/robot_model.h"

namespace slamm::robot {

struct IkOptions {
  std::optional<Eigen::Isometry3d> tool;  // in the last link's frame; default: arm.endpoint
  double position_tolerance = 1e-4;       // m
  double orientation_tolerance = 1e-3;    // rad
  int max_iterations = 100;               // per attempt
  int max_attempts = 30;                  // the start configuration, then random restarts
  // Metres that one radian of orientation error weighs as: the ratio of the tolerances the
  // grasp planner needs (about 1 mm to 0.5 deg) is ~0.1 m/rad; more keeps rotation from
  // being neglected while far away.
  double orientation_weight = 0.2;
  double damping = 1e-4;  // constant part of the damping (m^2), keeps singular poses solvable
  // An attempt stalls when its weighted error has not dropped by 1 % in this many iterations.
  int stall_iterations = 10;
  std::uint32_t seed = 0;  // of the restarts' random stream
};

enum class IkStatus {
  solved,         // within both tolerances
  not_converged,  // every attempt ran out or stalled: q is the closest configuration found
  invalid_input,  // target not a finite rigid transform, or start not finite
};
const char* to_string(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::not_converged;
  JointVector q = JointVector::Zero();  // always within the joint limits
  int iterations = 0;                   // over all attempts
  int attempts = 0;
  double position_error = 0;     // m, at q
  double orientation_error = 0;  // rad, at q
  bool solved() const noexcept { return status == IkStatus::solved; }
};

// Solves for the tool pose `target` (base frame) starting from `start` (clamped into limits).
IkResult solve_ik(const ArmModel& arm, const Eigen::Isometry3d& target, const JointVector& start,
                  const IkOptions& options = {});

}  // namespace slamm::robot
