#include "robot/kinematics/ik.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "robot/kinematics/jacobian.h"
#include "robot/kinematics/sampling.h"
#include "robot/kinematics/transforms.h"

namespace slamm::robot {

const char* to_string(IkStatus status) {
  switch (status) {
    case IkStatus::solved:
      return "solved";
    case IkStatus::not_converged:
      return "not converged";
    case IkStatus::invalid_input:
      return "invalid input";
  }
  return "unknown";
}

namespace {

bool is_rigid(const Eigen::Isometry3d& t) {
  if (!t.matrix().allFinite()) return false;
  const Eigen::Matrix3d r = t.linear();
  return (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
         r.determinant() > 0;
}

// The damped step for the joints that can move: a joint at a limit whose step would push it
// further out is locked and the step re-solved without it. Plain clamping would instead throw
// that joint's share of the step away and leave the others' as if it had moved, which
// crawls along the limit when the solution lies on it (targets near the workspace edge).
JointVector projected_step(const ArmModel& arm, const JointVector& q, const Jacobian& j,
                           const Eigen::Matrix<double, 6, 1>& e, double damping) {
  Eigen::Array<bool, kArmDof, 1> locked = Eigen::Array<bool, kArmDof, 1>::Constant(false);
  JointVector dq;
  for (int pass = 0; pass <= kArmDof; ++pass) {
    Jacobian jf = j;
    for (int i = 0; i < kArmDof; ++i) {
      if (locked[i]) jf.col(i).setZero();
    }
    Eigen::Matrix<double, kArmDof, kArmDof> h = jf.transpose() * jf;
    h.diagonal().array() += damping;
    dq = h.ldlt().solve(jf.transpose() * e);  // a zeroed column gives dq_i = 0
    bool changed = false;
    for (int i = 0; i < kArmDof; ++i) {
      const bool pushes_out =
          (q[i] <= arm.lower[i] && dq[i] < 0) || (q[i] >= arm.upper[i] && dq[i] > 0);
      if (pushes_out && !locked[i]) locked[i] = changed = true;
    }
    if (!changed) break;
  }
  return dq;
}

}  // namespace

IkResult solve_ik(const ArmModel& arm, const Eigen::Isometry3d& target, const JointVector& start,
                  const IkOptions& o) {
  IkResult best;
  best.q = clamp_to_limits(arm, start.allFinite() ? start : JointVector::Zero());
  if (!is_rigid(target) || !start.allFinite()) {
    best.status = IkStatus::invalid_input;
    return best;
  }
  const Eigen::Isometry3d tool = o.tool.value_or(arm.endpoint);
  const double w = o.orientation_weight;
  // Progress measure for picking the closest configuration: how many tolerances away.
  const auto badness = [&](double ep, double eo) {
    return std::max(ep / o.position_tolerance, eo / o.orientation_tolerance);
  };
  double best_badness = std::numeric_limits<double>::infinity();
  std::mt19937 rng(o.seed);
  Jacobian j;
  Eigen::Matrix<double, 6, 1> e;
  for (int attempt = 0; attempt < o.max_attempts; ++attempt) {
    JointVector q = attempt == 0 ? best.q : random_configuration(arm, rng);
    ++best.attempts;
    double attempt_best = std::numeric_limits<double>::infinity();
    int since_progress = 0;
    for (int it = 0; it < o.max_iterations; ++it) {
      const Eigen::Isometry3d pose = tool_pose_and_jacobian(arm, q, tool, j);
      e.head<3>() = target.translation() - pose.translation();
      e.tail<3>() = rotation_error(target.linear(), pose.linear());
      ++best.iterations;
      const double ep = e.head<3>().norm(), eo = e.tail<3>().norm();
      if (const double b = badness(ep, eo); b < best_badness) {
        best_badness = b;
        best.q = q;
        best.position_error = ep;
        best.orientation_error = eo;
      }
      if (ep <= o.position_tolerance && eo <= o.orientation_tolerance) {
        best.status = IkStatus::solved;
        return best;
      }
      // Weighted LM step: (Jw^T Jw + (E + lambda) I) dq = Jw^T ew, E = |ew|^2 / 2.
      e.tail<3>() *= w;
      j.bottomRows<3>() *= w;
      const double energy = 0.5 * e.squaredNorm();
      q = clamp_to_limits(arm, q + projected_step(arm, q, j, e, energy + o.damping));
      if (energy < 0.99 * attempt_best) {
        attempt_best = energy;
        since_progress = 0;
      } else if (++since_progress >= o.stall_iterations) {
        break;  // stuck at a limit or in a local minimum: restart elsewhere
      }
    }
  }
  best.status = IkStatus::not_converged;
  return best;
}

}  // namespace slamm::robot
