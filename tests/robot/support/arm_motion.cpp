#include "tests/robot/support/arm_motion.h"

#include <algorithm>
#include <cmath>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/ik.h"

namespace slamm::test {

Eigen::Isometry3d gripper_down(const Eigen::Vector3d& position, double yaw, double tilt) {
  Eigen::Matrix3d R;
  // Columns: gripper x, y (finger opening) and z (approach), in the world.
  R.col(1) = Eigen::Vector3d(-std::sin(yaw), std::cos(yaw), 0);
  R.col(2) = -Eigen::Vector3d::UnitZ();
  R.col(0) = R.col(1).cross(R.col(2));
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(-tilt, Eigen::Vector3d::UnitY()).toRotationMatrix() * R;
  T.translation() = position;
  return T;
}

std::optional<JointVector> solve(const robot::ArmModel& arm, const sim::Pose& T_world_base,
                                 const Eigen::Isometry3d& target, const JointVector& seed) {
  const robot::IkResult r = robot::solve_ik(arm, T_world_base.inverse() * target, seed);
  if (!r.solved()) return std::nullopt;
  return r.q;
}

std::optional<std::vector<JointVector>> cartesian_line(const robot::ArmModel& arm,
                                                       const sim::Pose& T_world_base,
                                                       const JointVector& start,
                                                       const Eigen::Isometry3d& target,
                                                       double step) {
  const Eigen::Isometry3d from = T_world_base * robot::endpoint_pose(arm, start);
  const int n = std::max(
      1, static_cast<int>(std::ceil((target.translation() - from.translation()).norm() / step)));
  const Eigen::Quaterniond q0(from.linear()), q1(target.linear());
  robot::IkOptions options;
  options.max_attempts = 1;  // no random restarts: stay on the start's branch
  std::vector<JointVector> path;
  JointVector q = start;
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q0.slerp(s, q1).toRotationMatrix();
    T.translation() = from.translation() + s * (target.translation() - from.translation());
    const robot::IkResult r = robot::solve_ik(arm, T_world_base.inverse() * T, q, options);
    if (!r.solved() || (r.q - q).cwiseAbs().maxCoeff() > 0.2) return std::nullopt;
    q = r.q;
    path.push_back(q);
  }
  return path;
}

void append_smooth(std::vector<ArmWaypoint>& waypoints, const robot::ArmModel& arm,
                   const JointVector& from, const std::vector<JointVector>& path, double speed,
                   double joint_fraction) {
  // Progress of each segment in seconds at the cruise limits.
  std::vector<double> progress{0.0};
  JointVector q0 = from;
  Eigen::Vector3d p0 = robot::endpoint_pose(arm, q0).translation();
  for (const JointVector& q : path) {
    const Eigen::Vector3d p = robot::endpoint_pose(arm, q).translation();
    double u = speed > 0 ? (p - p0).norm() / speed : 0.0;
    u = std::max(
        u, ((q - q0).cwiseAbs().array() / (joint_fraction * arm.max_velocity.array())).maxCoeff());
    progress.push_back(progress.back() + u);
    q0 = q;
    p0 = p;
  }
  // smoothstep's peak rate is 1.5 times its mean.
  const double total = progress.back(), duration = std::max(1.5 * total, 0.01);
  const double t0 = waypoints.empty() ? 0.0 : waypoints.back().time;
  double previous = t0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const double target = total > 0 ? progress[i + 1] / total : 1.0;
    double lo = 0, hi = 1;  // invert smoothstep by bisection
    for (int k = 0; k < 50; ++k) {
      const double mid = (lo + hi) / 2;
      (mid * mid * (3 - 2 * mid) < target ? lo : hi) = mid;
    }
    // Two physics steps at least between waypoints, times strictly increasing.
    const double t = std::max(t0 + duration * hi, previous + 0.004);
    waypoints.push_back({t, path[i]});
    previous = t;
  }
}

std::vector<JointVector> joint_line(const JointVector& from, const JointVector& to) {
  const int n = std::max(1, static_cast<int>(std::ceil((to - from).cwiseAbs().maxCoeff() / 0.05)));
  std::vector<JointVector> path;
  for (int i = 1; i <= n; ++i) path.push_back(from + (to - from) * (static_cast<double>(i) / n));
  return path;
}

hardware::CommandResult run(hardware::RobotInterface& robot,
                            const hardware::JointTrajectory& trajectory) {
  if (hardware::CommandResult r = robot.send_trajectory(trajectory); !r.ok()) return r;
  return robot.wait(trajectory.duration() + 5.0);
}

}  // namespace slamm::test
