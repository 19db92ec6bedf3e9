#include "robot/planning/underside_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/ik.h"
#include "robot/kinematics/sampling.h"

namespace slamm::planning {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Hold points near the view's, the view's own first: nearer or farther along the optical axis,
// further to the arm's side or in the middle, lower. (The default scene's figure is shown
// 0.2 m nearer the camera than the view's hold point: there the wrist is beyond it.)
std::vector<Eigen::Vector3d> hold_points(const Eigen::Isometry3d& T_base_camera, robot::Side arm,
                                         const ViewOptions& view) {
  std::vector<Eigen::Vector3d> out;
  for (const double drop : {0.0, 0.1, 0.2}) {
    for (const double lateral : {view.lateral, 2 * view.lateral, 0.0}) {
      for (const double distance : {view.distance, view.distance - 0.1, view.distance + 0.1, view.distance - 0.2}) {
        ViewOptions o = view;
        o.distance = distance;
        o.lateral = lateral;
        out.push_back(hold_point(T_base_camera, arm, o) - Eigen::Vector3d(0, 0, drop));
      }
    }
  }
  return out;
}

// Whether one of the arm's links (its joint origins and the points between them) lies between
// the camera and the object.
bool hidden_by_arm(const robot::ArmModel& arm, const JointVector& q, const Eigen::Vector3d& camera,
                   const Eigen::Vector3d& object, double object_radius, double link_radius) {
  const robot::ArmFrames f = robot::arm_frames(arm, q);
  const Eigen::Vector3d sight = object - camera;
  const double range = sight.norm();
  const Eigen::Vector3d dir = sight / range;
  const auto hides = [&](const Eigen::Vector3d& p) {
    const Eigen::Vector3d v = p - camera;
    const double along = v.dot(dir);
    if (along <= 0 || along >= range - object_radius) return false;
    return (v - along * dir).norm() < link_radius + object_radius * along / range;
  };
  for (std::size_t i = 0; i < f.links.size(); ++i) {
    if (hides(f.links[i].translation())) return true;
    if (i > 0 && hides((f.links[i].translation() + f.links[i - 1].translation()) / 2)) return true;
  }
  return false;
}

}  // namespace

std::optional<UndersideView> underside_view(const CollisionChecker& carrying, const JointVector& q_from,
                                            const Eigen::Isometry3d& T_endpoint_object,
                                            const Eigen::Isometry3d& T_base_camera, double object_radius,
                                            const ViewOptions& view, const UndersideOptions& o) {
  const robot::ArmModel& arm = carrying.arm_model();
  // In the object's frame: from the object to the wrist; the underside faces the other way.
  const Eigen::Vector3d underside_in_object = T_endpoint_object.linear().col(2);
  const Eigen::Vector3d camera = T_base_camera.translation();
  const Eigen::Isometry3d T_base_object_from = robot::endpoint_pose(arm, q_from) * T_endpoint_object;
  std::mt19937 rng(o.seed);
  const auto pose_for = [&](const Eigen::Vector3d& hold, const Eigen::Matrix3d& R) {
    Eigen::Isometry3d T_base_object = Eigen::Isometry3d::Identity();
    T_base_object.linear() = R;
    T_base_object.translation() = hold;
    return T_base_object * T_endpoint_object.inverse();
  };
  const auto usable = [&](const JointVector& q, const Eigen::Vector3d& hold) {
    return carrying.valid(q) && !hidden_by_arm(arm, q, camera, hold, object_radius, o.link_radius);
  };
  robot::IkOptions follow;
  follow.max_attempts = 1;  // stay on the previous keyframe's branch
  // Keyframes from q_from that turn the object in place (its hold point and orientation
  // interpolated) onto the pose q at (hold, R), every step motion-checked; nothing when a step
  // fails. A joint-space transit there instead swung the object out of the image, and a fast
  // one from upside down out of the fingers.
  const auto turn_to = [&](const JointVector& q, const Eigen::Vector3d& hold, const Eigen::Matrix3d& R)
      -> std::optional<std::vector<JointVector>> {
    const Eigen::Quaterniond q0(T_base_object_from.linear()), q1(R);
    const int steps = std::max(1, static_cast<int>(std::ceil(q0.angularDistance(q1) / kDeg / o.turn_step_deg)));
    std::vector<JointVector> path;
    JointVector previous = q_from;
    for (int i = 1; i < steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      const Eigen::Vector3d at = (1 - t) * T_base_object_from.translation() + t * hold;
      const robot::IkResult r = robot::solve_ik(arm, pose_for(at, q0.slerp(t, q1).toRotationMatrix()), previous, follow);
      if (!r.solved() || !carrying.valid(r.q) || !carrying.motion_valid(previous, r.q)) return std::nullopt;
      path.push_back(previous = r.q);
    }
    if (!carrying.motion_valid(previous, q)) return std::nullopt;
    path.push_back(q);
    return path;
  };

  UndersideView out;
  Eigen::Matrix3d R_found = Eigen::Matrix3d::Identity();
  bool found = false;
  for (const Eigen::Vector3d& hold : hold_points(T_base_camera, carrying.arm(), view)) {
    const Eigen::Vector3d to_camera = (camera - hold).normalized();
    const Eigen::Vector3d across = to_camera.unitOrthogonal(), across2 = to_camera.cross(across);
    for (double facing = 0; facing <= o.max_facing_deg + 1e-9 && !found; facing += o.facing_step_deg) {
      const int azimuths = facing > 0 ? 8 : 1;
      for (int a = 0; a < azimuths && !found; ++a) {
        const double phi = 2 * std::numbers::pi * a / azimuths;
        const Eigen::Vector3d tilt_axis = std::cos(phi) * across + std::sin(phi) * across2;
        const Eigen::Vector3d u = Eigen::AngleAxisd(facing * kDeg, tilt_axis) * to_camera;
        const Eigen::Matrix3d R0 =
            Eigen::Quaterniond::FromTwoVectors(underside_in_object, u).toRotationMatrix();
        for (double spin = 0; spin < 360 - 1e-9 && !found; spin += o.spin_step_deg) {
          const Eigen::Matrix3d R = Eigen::AngleAxisd(spin * kDeg, u) * R0;
          const Eigen::Isometry3d target = pose_for(hold, R);
          for (int s = 0; s < o.ik_starts && !found; ++s) {
            const JointVector start = s == 0   ? q_from
                                      : s == 1 ? robot::baxter_neutral_configuration()
                                               : robot::random_configuration(arm, rng);
            robot::IkOptions ik;
            ik.max_attempts = 2;
            ik.seed = static_cast<std::uint32_t>(rng());
            const robot::IkResult r = robot::solve_ik(arm, target, start, ik);
            if (!r.solved() || !usable(r.q, hold)) continue;
            auto turn = turn_to(r.q, hold, R);
            if (!turn) continue;
            out.path = std::move(*turn);
            R_found = R;
            out.hold_point = hold;
            out.facing_deg = facing;
            found = true;
          }
        }
      }
    }
    if (found) break;
  }
  if (!found) return std::nullopt;
  out.turn_keyframes = static_cast<int>(out.path.size());
  // The sweep: tilted either way about two axes across the line of sight, back in between.
  const Eigen::Vector3d to_camera = (camera - out.hold_point).normalized();
  // Horizontal where the line of sight is not vertical.
  const Eigen::Vector3d horizontal = to_camera.cross(Eigen::Vector3d::UnitZ());
  const Eigen::Vector3d across = horizontal.norm() > 1e-6 ? horizontal.normalized() : to_camera.unitOrthogonal();
  const Eigen::Vector3d across2 = to_camera.cross(across);
  for (const Eigen::Vector3d& axis : {across, across2}) {
    for (const double tilt : {o.sweep_deg, -o.sweep_deg, 0.0}) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(tilt * kDeg, axis) * R_found;
      const robot::IkResult r = robot::solve_ik(arm, pose_for(out.hold_point, R), out.path.back(), follow);
      if (r.solved() && usable(r.q, out.hold_point) && carrying.motion_valid(out.path.back(), r.q))
        out.path.push_back(r.q);
    }
  }
  return out;
}

}  // namespace slamm::planning
