// Timing of IK for `slamm bench`: solves targets that are reachable by construction (the
// endpoint pose of uniform random in-limit configurations) from baxter_interface's neutral
// pose, and reports the success rate and microseconds per solve.
#pragma once

#include <cstdint>

#include "robot/kinematics/ik.h"
#include "robot/kinematics/robot_model.h"

namespace slamm::robot {

struct IkBenchStats {
  int poses = 0;
  int solved = 0;
  double success_rate = 0;  // solved / poses
  // Wall-clock time of each solve_ik call, solved or not, after a warm-up.
  double median_us = 0, mean_us = 0, p95_us = 0, max_us = 0;
  double mean_iterations = 0, mean_attempts = 0;
  // Over the solved poses, measured again with forward kinematics.
  double max_position_error_m = 0, max_orientation_error_rad = 0;
  int outside_limits = 0;  // solutions with a joint outside its limits (must be 0)
};

// Deterministic for a seed (the targets and each solve's restarts derive from it).
IkBenchStats bench_ik(const ArmModel& arm, int poses, std::uint32_t seed,
                      const IkOptions& options = {});

}  // namespace slamm::robot
