#include "robot/planning/cartesian_line.h"

#include <algorithm>
#include <cmath>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/ik.h"
#include "robot/kinematics/transforms.h"

namespace slamm::planning {

LineResult cartesian_line(const CollisionChecker& checker, const JointVector& q_start,
                          const Eigen::Isometry3d& goal, const LineOptions& o) {
  const robot::ArmModel& arm = checker.arm_model();
  const Eigen::Isometry3d start = robot::endpoint_pose(arm, q_start);
  const double travel = (goal.translation() - start.translation()).norm();
  const double turn = robot::rotation_distance(goal.linear(), start.linear());
  const int n =
      std::max(1, static_cast<int>(std::ceil(std::max(travel / o.step_m, turn / o.step_rad))));
  const Eigen::Quaterniond r0(start.linear()), r1(goal.linear());
  LineResult out;
  out.path.push_back(q_start);
  robot::IkOptions ik;
  ik.max_attempts = 1;  // a restart would land anywhere: the line must stay on its branch
  for (int i = 1; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
    target.linear() = r0.slerp(s, r1).toRotationMatrix();
    target.translation() = start.translation() + s * (goal.translation() - start.translation());
    const JointVector& previous = out.path.back();
    const robot::IkResult r = robot::solve_ik(arm, target, previous, ik);
    if (!r.solved()) {
      out.status = LineResult::Status::no_ik;
      out.detail = "no IK at step " + std::to_string(i) + "/" + std::to_string(n);
      return out;
    }
    if ((r.q - previous).cwiseAbs().maxCoeff() > o.max_joint_step) {
      out.status = LineResult::Status::discontinuous;
      out.detail = "joint jump at step " + std::to_string(i) + "/" + std::to_string(n);
      return out;
    }
    if (!checker.motion_valid(previous, r.q)) {
      out.status = LineResult::Status::in_collision;
      const auto c = checker.first_contact(r.q);
      out.detail = "collision at step " + std::to_string(i) + "/" + std::to_string(n) +
                   (c ? ": " + c->a + " - " + c->b : std::string());
      return out;
    }
    out.path.push_back(r.q);
  }
  return out;
}

}  // namespace slamm::planning
