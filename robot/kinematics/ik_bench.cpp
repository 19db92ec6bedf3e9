#include "robot/kinematics/ik_bench.h"

#include <algorithm>
#include <chrono>
#include <random>
#include <vector>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/sampling.h"
#include "robot/kinematics/transforms.h"

namespace slamm::robot {

IkBenchStats bench_ik(const ArmModel& arm, int poses, std::uint32_t seed,
                      const IkOptions& options) {
  IkBenchStats s;
  if (poses <= 0) return s;
  std::mt19937 rng(seed);
  const Eigen::Isometry3d tool = options.tool.value_or(arm.endpoint);
  const JointVector start = baxter_neutral_configuration();
  const auto next_seed = [&] {
    return static_cast<std::uint32_t>(rng());
  };  // mt19937 yields 32 bits
  const auto solve = [&](const Eigen::Isometry3d& target, std::uint32_t solve_seed) {
    IkOptions o = options;
    o.seed = solve_seed;
    return solve_ik(arm, target, start, o);
  };
  for (int i = 0; i < std::min(poses, 10); ++i)
    solve(tool_pose(arm, random_configuration(arm, rng), tool), next_seed());  // warm-up

  std::vector<double> us;
  us.reserve(static_cast<std::size_t>(poses));
  double iterations = 0, attempts = 0;
  for (int i = 0; i < poses; ++i) {
    const Eigen::Isometry3d target = tool_pose(arm, random_configuration(arm, rng), tool);
    const std::uint32_t solve_seed = next_seed();
    const auto t0 = std::chrono::steady_clock::now();
    const IkResult r = solve(target, solve_seed);
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    iterations += r.iterations;
    attempts += r.attempts;
    if (!within_limits(arm, r.q)) ++s.outside_limits;
    if (!r.solved()) continue;
    ++s.solved;
    const Eigen::Isometry3d reached = tool_pose(arm, r.q, tool);
    s.max_position_error_m =
        std::max(s.max_position_error_m, (reached.translation() - target.translation()).norm());
    s.max_orientation_error_rad =
        std::max(s.max_orientation_error_rad, rotation_distance(reached.linear(), target.linear()));
  }
  s.poses = poses;
  s.success_rate = static_cast<double>(s.solved) / poses;
  s.mean_iterations = iterations / poses;
  s.mean_attempts = attempts / poses;
  std::sort(us.begin(), us.end());
  const auto at = [&](double f) {
    return us[static_cast<std::size_t>(f * static_cast<double>(us.size() - 1))];
  };
  s.median_us = at(0.5);
  s.p95_us = at(0.95);
  s.max_us = us.back();
  double sum = 0;
  for (double u : us) sum += u;
  s.mean_us = sum / poses;
  return s;
}

}  // namespace slamm::robot
