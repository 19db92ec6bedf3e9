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

// One keyframe of the view, angles in degrees. The first keyframes turn the hand aside (a
// share of the side-on turn, see view_keyframes); the others spin the object about the
// gripper's axis and tilt it about the camera's horizontal axis, from as far aside as the arm
// reached.
struct ViewStep {
  double aside = 0;  // (0, 1] while turning aside, 0 after
  double spin = 0, tilt = 0;
};

// Turn aside, then sweep to -limit, across to +limit, back to 0, then tilt towards and away
// from the camera and back; consecutive keyframes at most `step` apart.
std::vector<ViewStep> schedule(const ViewOptions& o, double aside_deg) {
  std::vector<ViewStep> out;
  const auto steps = [&](double from, double to) {
    return std::max(1, static_cast<int>(std::ceil(std::abs(to - from) / o.spin_step_deg)));
  };
  // In small steps: IK follows the arm's branch from each to the next, and the turn stops
  // where the arm can go no further.
  const int n_aside = static_cast<int>(std::ceil(aside_deg / o.aside_step_deg));
  for (int i = 1; aside_deg > 0 && i <= n_aside; ++i)
    out.push_back({.aside = static_cast<double>(i) / n_aside});
  const auto ramp = [&](double from, double to, double ViewStep::*angle) {
    for (int i = 1, n = steps(from, to); i <= n; ++i) {
      ViewStep s;
      s.*angle = from + (to - from) * i / n;
      out.push_back(s);
    }
  };
  ramp(0, -o.spin_limit_deg, &ViewStep::spin);
  ramp(-o.spin_limit_deg, o.spin_limit_deg, &ViewStep::spin);
  ramp(o.spin_limit_deg, 0, &ViewStep::spin);
  ramp(0, o.tilt_deg, &ViewStep::tilt);
  ramp(o.tilt_deg, -o.tilt_deg, &ViewStep::tilt);
  ramp(-o.tilt_deg, 0, &ViewStep::tilt);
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
  const Eigen::Isometry3d T_base_endpoint0 = robot::endpoint_pose(arm, q_start);
  const Eigen::Isometry3d T_base_object0 = T_base_endpoint0 * T_endpoint_object;
  ViewKeyframes out;
  out.hold_point = T_base_object0.translation();
  out.path.push_back(q_start);
  // The hand turned aside: the head camera looks down on the hold point, and a hand that
  // holds the object from above sits between them and hides most of it (the default scene's
  // figure, 3 x 5 cm at 0.8 m, showed a few hundred pixels past the gripper). Turned about
  // the axis across the line of sight and the hand's direction until the hand's direction is
  // square to the line of sight, the hand is beside the object in the image, and spinning
  // about the gripper's axis (the wrist's last joint) brings every side round to face the
  // camera with the hand out of the way.
  const Eigen::Vector3d hand = -T_base_endpoint0.linear().col(2);  // from the object to the wrist
  const Eigen::Vector3d to_camera = (T_base_camera.translation() - out.hold_point).normalized();
  // Tilting about the camera's x axis laid horizontal turns the object's top towards the
  // camera (+) or its underside (-).
  Eigen::Vector3d tilt_axis = T_base_camera.linear().col(0);
  tilt_axis.z() = 0;
  tilt_axis.normalize();
  Eigen::Vector3d aside_axis = to_camera.cross(hand);  // turns the hand away from the camera
  const double aside_deg =
      aside_axis.norm() < 1e-6 ? 0.0 : std::max(0.0, 90 - std::acos(std::clamp(hand.dot(to_camera), -1.0, 1.0)) / kDeg);
  if (aside_deg > 0) aside_axis.normalize();
  Eigen::Matrix3d aside = Eigen::Matrix3d::Identity();  // as far as the arm reached
  bool turning_aside = aside_deg > 0;
  robot::IkOptions ik;
  ik.max_attempts = 1;  // stay on the branch of the previous keyframe
  constexpr int w2 = robot::kArmDof - 1;
  double previous_spin = 0;
  for (const ViewStep& step : schedule(o, aside_deg)) {
    if (step.aside > 0 && !turning_aside) continue;  // the arm went no further aside
    ++out.requested;
    const Eigen::Matrix3d turn_aside = Eigen::AngleAxisd(step.aside * aside_deg * kDeg, aside_axis).toRotationMatrix();
    Eigen::Isometry3d T_base_object = Eigen::Isometry3d::Identity();
    T_base_object.linear() = step.aside > 0 ? Eigen::Matrix3d(turn_aside * T_base_object0.linear())
                                            : Eigen::Matrix3d(Eigen::AngleAxisd(step.tilt * kDeg, tilt_axis) *
                                                              Eigen::AngleAxisd(step.spin * kDeg, aside * hand) * aside *
                                                              T_base_object0.linear());
    T_base_object.translation() = out.hold_point;
    const Eigen::Isometry3d target = T_base_object * T_endpoint_object.inverse();
    const JointVector& previous = out.path.back();
    // A spin about the gripper's axis is w2 alone. Seeding IK with w2 already turned (either
    // way: the solver's axis may point up or down) finds that solution instead of one that
    // swings the elbow about.
    const double turn = (step.spin - previous_spin) * kDeg;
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
    if (!best) {
      if (step.aside > 0) turning_aside = false;
      continue;
    }
    if (step.aside > 0) aside = turn_aside;
    out.path.push_back(*best);
    previous_spin = step.spin;
    ++out.reached;
  }
  return out;
}

}  // namespace slamm::planning
