// A straight Cartesian line of the tool (the grasp approach, the poke, lifts and retreats):
// IK at small steps along the line, each step seeded with the previous solution and without
// random restarts so that the arm stays on one branch, a continuity check on the joint step,
// and a collision check of every step and of the motion between steps.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot/planning/collision_checker.h"

namespace slamm::planning {

struct LineOptions {
  double step_m = 0.005;         // tool travel per IK step
  double step_rad = 0.05;        // tool rotation per IK step (lines that also turn)
  double max_joint_step = 0.15;  // rad per IK step: more means IK jumped to another branch
};

struct LineResult {
  enum class Status { ok, no_ik, discontinuous, in_collision };
  Status status = Status::ok;
  std::vector<JointVector> path;  // start configuration first, then one per step
  std::string detail;
  bool ok() const noexcept { return status == Status::ok; }
};

// The tool (arm endpoint) from its pose at q_start straight to `goal` (base frame), position
// interpolated linearly, orientation by slerp.
LineResult cartesian_line(const CollisionChecker& checker, const JointVector& q_start,
                          const Eigen::Isometry3d& goal, const LineOptions& options = {});

}  // namespace slamm::planning
