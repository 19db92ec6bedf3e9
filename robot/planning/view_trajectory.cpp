#include "robot/planning/view_trajectory.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/ik.h"

namespace slamm::planning {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// (spin, tilt) in degrees: sweep to -limit, across to +limit, back to 0, then tilt towards
// and away from the camera and back; consecutive keyframes at most `step` apart.
std::vector<std::pair<double, double>> schedule(const ViewOptions& o) {
  std::vector<std::pair<double, double>> out;
  const auto ramp = [&](double from, double to, bool tilt) {
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(to - from) / o.spin_step_deg)));
    for (int i = 1; i <= n; ++i) {
      const double v = from + (to - from) * i / n;
      out.emplace_back(tilt ? 0.0 : v, tilt ? v : 0.0);
    }
  };
  ramp(0, -o.spin_limit_deg, false);
  ramp(-o.spin_limit_deg, o.spin_limit_deg, false);
  ramp(o.spin_limit_deg, 0, false);
  ramp(0, o.tilt_deg, true);
  ramp(o.tilt_deg, -o.tilt_deg, true);
  ramp(-o.tilt_deg, 0, true);
  return out;
}

}  // namespace

Eigen::Vector3d hold_point(const Eigen::Isometry3d& T_base_camera, robot::Side arm,
                           const ViewOptions& o) {
  const Eigen::Vector3d ahead = T_base_camera * Eigen::Vector3d(0, 0, o.distance);
  Eigen::Vector3d side = T_base_camera.linear().col(0);  // image right
  side.z() = 0;
  side.normalize();
  // The camera's right is the robot's right when it looks forward: the left arm holds to
  // the image's left.
  const double towards = side.y() > 0 ? 1.0 : -1.0;
  return ahead + side * o.lateral * (arm == robot::Side::left ? towards : -towards);
}

Eigen::Isometry3d view_start_pose(const Eigen::Isometry3d& T_base_object_now,
                                  const Eigen::Isometry3d& T_endpoint_object,
                                  const Eigen::Vector3d& hold) {
  Eigen::Isometry3d T_base_object = T_base_object_now;
  T_base_object.translation() = hold;
  return T_base_object * T_endpoint_object.inverse();
}

JointVector centre_wrist_roll(const CollisionChecker& carrying, const JointVector& q_start,
                              const Eigen::Isometry3d& T_endpoint_object) {
  const robot::ArmModel& arm = carrying.arm_model();
  constexpr int w2 = robot::kArmDof - 1;
  const double mid = (arm.lower[w2] + arm.upper[w2]) / 2;
  const double off = q_start[w2] - mid;
  const Eigen::Isometry3d T_base_object = robot::endpoint_pose(arm, q_start) * T_endpoint_object;
  JointVector best = q_start;
  robot::IkOptions ik;
  ik.max_attempts = 1;
  for (const double turn : {-off, off}) {
    Eigen::Isometry3d turned = T_base_object;
    turned.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * T_base_object.linear();
    JointVector seed = q_start;
    seed[w2] = mid;
    const robot::IkResult r = robot::solve_ik(arm, turned * T_endpoint_object.inverse(), seed, ik);
    if (r.solved() && std::abs(r.q[w2] - mid) < std::abs(best[w2] - mid) && carrying.valid(r.q))
      best = r.q;
  }
  return best;
}

ViewKeyframes view_keyframes(const CollisionChecker& carrying, const JointVector& q_start,
                             const Eigen::Isometry3d& T_endpoint_object,
                             const Eigen::Isometry3d& T_base_camera, const ViewOptions& o) {
  const robot::ArmModel& arm = carrying.arm_model();
  const Eigen::Isometry3d T_base_object0 = robot::endpoint_pose(arm, q_start) * T_endpoint_object;
  ViewKeyframes out;
  out.hold_point = T_base_object0.translation();
  out.path.push_back(q_start);
  // Tilting about the camera's x axis laid horizontal turns the object's top towards the
  // camera (+) or its underside (-); spinning about the vertical shows its sides.
  Eigen::Vector3d tilt_axis = T_base_camera.linear().col(0);
  tilt_axis.z() = 0;
  tilt_axis.normalize();
  robot::IkOptions ik;
  ik.max_attempts = 1;  // stay on the branch of the previous keyframe
  constexpr int w2 = robot::kArmDof - 1;
  double previous_spin = 0;
  for (const auto& [spin, tilt] : schedule(o)) {
    ++out.requested;
    Eigen::Isometry3d T_base_object = Eigen::Isometry3d::Identity();
    T_base_object.linear() =
        Eigen::AngleAxisd(tilt * kDeg, tilt_axis).toRotationMatrix() *
        Eigen::AngleAxisd(spin * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        T_base_object0.linear();
    T_base_object.translation() = out.hold_point;
    const Eigen::Isometry3d target = T_base_object * T_endpoint_object.inverse();
    const JointVector& previous = out.path.back();
    // A top-down grasp holds the object on the wrist's last axis: a spin is then w2 alone.
    // Seeding IK with w2 already turned (either way: the axis may point up or down) finds
    // that solution instead of one that swings the elbow about.
    const double turn = (spin - previous_spin) * kDeg;
    std::optional<JointVector> best;
    double best_move = std::numeric_limits<double>::infinity();
    for (const double w2_turn : {turn, -turn, 0.0}) {
      JointVector seed = previous;
      seed[w2] += w2_turn;
      const robot::IkResult r = robot::solve_ik(arm, target, seed, ik);
      if (!r.solved()) continue;
      const double move = (r.q - previous).head<w2>().norm();  // everything but w2
      if (move < best_move && carrying.motion_valid(previous, r.q)) {
        best = r.q;
        best_move = move;
      }
    }
    if (!best) continue;
    out.path.push_back(*best);
    previous_spin = spin;
    ++out.reached;
  }
  return out;
}

}  // namespace slamm::planning
