#include "robot/ros/joint_messages.h"

#include <fmt/format.h>

#include <cmath>
#include <algorithm>

namespace slamm::ros1 {
namespace {

using hardware::ArmWaypoint;
using robot::JointVector;
using robot::kArmDof;
using robot::Side;

constexpr Side kSides[2] = {Side::left, Side::right};

const std::string& finger_joint(const robot::RobotModel& model, Side side) {
  return model.description().gripper(side).finger_joint;
}
const std::string& mimic_joint(const robot::RobotModel& model, Side side) {
  return model.description().gripper(side).mimic_joint;
}

// The mimic finger's position from the commanded one (the description's multiplier, offset).
double mimic_position(const robot::RobotModel& model, Side side, double finger) {
  const robot::RobotDescription& d = model.description();
  const auto j = model.joint_index(mimic_joint(model, side));
  if (!j || !d.joints[*j].mimic) return -finger;
  return d.joints[*j].mimic->multiplier * finger + d.joints[*j].mimic->offset;
}

}  // namespace

trajectory_msgs::JointTrajectory arm_trajectory_to_ros(const robot::ArmModel& arm,
                                                       const std::vector<ArmWaypoint>& waypoints,
                                                       const JointVector& start) {
  trajectory_msgs::JointTrajectory msg;
  msg.joint_names.assign(arm.joint_names.begin(), arm.joint_names.end());
  const hardware::ArmSpline spline(waypoints, start);
  for (const ArmWaypoint& w : waypoints) {
    const hardware::ArmSample s = spline.at(w.time);
    trajectory_msgs::JointTrajectoryPoint p;
    for (int i = 0; i < kArmDof; ++i) {
      p.positions.push_back(w.q[i]);
      p.velocities.push_back(s.velocity[i]);
      p.accelerations.push_back(s.acceleration[i]);
    }
    p.time_from_start = ros::Duration(w.time);
    msg.points.push_back(std::move(p));
  }
  return msg;
}

std::optional<std::vector<ArmWaypoint>> arm_trajectory_from_ros(
    const robot::ArmModel& arm, const trajectory_msgs::JointTrajectory& msg, std::string& why) {
  std::vector<int> column(kArmDof);
  std::fill(column.begin(), column.end(), -1);
  for (std::size_t c = 0; c < msg.joint_names.size(); ++c) {
    int found = -1;
    for (int i = 0; i < kArmDof; ++i)
      if (joint_name(arm, i) == msg.joint_names[c]) found = i;
    if (found < 0) {
      why = fmt::format("joint '{}' is not a joint of the {} arm", msg.joint_names[c],
                        arm.side == Side::left ? "left" : "right");
      return std::nullopt;
    }
    if (column[static_cast<std::size_t>(found)] >= 0) {
      why = fmt::format("joint '{}' is named twice", msg.joint_names[c]);
      return std::nullopt;
    }
    column[static_cast<std::size_t>(found)] = static_cast<int>(c);
  }
  for (int i = 0; i < kArmDof; ++i) {
    if (column[static_cast<std::size_t>(i)] < 0) {
      why = fmt::format("the trajectory does not name joint '{}'", joint_name(arm, i));
      return std::nullopt;
    }
  }
  std::vector<ArmWaypoint> waypoints;
  for (std::size_t k = 0; k < msg.points.size(); ++k) {
    const trajectory_msgs::JointTrajectoryPoint& p = msg.points[k];
    if (p.positions.size() != msg.joint_names.size()) {
      why = fmt::format("point {} has {} positions for {} joints", k, p.positions.size(),
                        msg.joint_names.size());
      return std::nullopt;
    }
    ArmWaypoint w;
    w.time = p.time_from_start.toSec();
    for (int i = 0; i < kArmDof; ++i) w.q[i] = p.positions[static_cast<std::size_t>(column[static_cast<std::size_t>(i)])];
    waypoints.push_back(w);
  }
  return waypoints;
}

sensor_msgs::JointState joint_state_to_ros(const robot::RobotModel& model,
                                           const hardware::JointState& state, const ros::Time& stamp) {
  sensor_msgs::JointState msg;
  msg.header.stamp = stamp;
  auto add = [&](const std::string& name, double q, double v) {
    msg.name.push_back(name);
    msg.position.push_back(q);
    msg.velocity.push_back(v);
  };
  for (Side side : kSides) {
    const robot::ArmModel& arm = model.arm(side);
    const JointVector& q = side == Side::left ? state.position.left : state.position.right;
    const JointVector& v = side == Side::left ? state.velocity.left : state.velocity.right;
    for (int i = 0; i < kArmDof; ++i) add(joint_name(arm, i), q[i], v[i]);
  }
  add(model.description().head.pan_joint, state.position.head_pan, state.velocity.head_pan);
  for (Side side : kSides) {
    const auto k = static_cast<std::size_t>(side);
    const double q = state.position.gripper[k], v = state.velocity.gripper[k];
    add(finger_joint(model, side), q, v);
    add(mimic_joint(model, side), mimic_position(model, side, q), mimic_position(model, side, v));
  }
  return msg;
}

bool merge_joint_state(const robot::RobotModel& model, const sensor_msgs::JointState& msg,
                       hardware::JointState& state, JointStateParts& parts, std::string& why) {
  if (msg.position.size() != msg.name.size() ||
      (!msg.velocity.empty() && msg.velocity.size() != msg.name.size())) {
    why = fmt::format("{} names, {} positions and {} velocities", msg.name.size(),
                      msg.position.size(), msg.velocity.size());
    return false;
  }
  for (std::size_t c = 0; c < msg.name.size(); ++c) {
    const bool has_v = !msg.velocity.empty();
    if (!std::isfinite(msg.position[c]) || (has_v && !std::isfinite(msg.velocity[c]))) {
      why = fmt::format("joint '{}' is not finite", msg.name[c]);
      return false;
    }
  }
  // Where each name goes: a slot of the state, found once per message.
  parts = {};
  int arm_joints[2] = {0, 0};
  for (std::size_t c = 0; c < msg.name.size(); ++c) {
    const std::string& name = msg.name[c];
    const double q = msg.position[c];
    const bool has_v = !msg.velocity.empty();
    const double v = has_v ? msg.velocity[c] : 0.0;
    for (Side side : kSides) {
      const auto k = static_cast<std::size_t>(side);
      const robot::ArmModel& arm = model.arm(side);
      JointVector& pq = side == Side::left ? state.position.left : state.position.right;
      JointVector& pv = side == Side::left ? state.velocity.left : state.velocity.right;
      for (int i = 0; i < kArmDof; ++i) {
        if (joint_name(arm, i) != name) continue;
        pq[i] = q;
        if (has_v) pv[i] = v;
        ++arm_joints[k];
      }
      if (name == finger_joint(model, side)) {
        state.position.gripper[k] = q;
        if (has_v) state.velocity.gripper[k] = v;
        parts.grippers[k] = true;
      }
    }
    if (name == model.description().head.pan_joint) {
      state.position.head_pan = q;
      if (has_v) state.velocity.head_pan = v;
      parts.head = true;
    }
  }
  for (int k = 0; k < 2; ++k) parts.arms[k] = arm_joints[k] == kArmDof;
  return true;
}

}  // namespace slamm::ros1
