#include "robot/sim/robot_joints.h"

#include <stdexcept>

#include "robot/sim/robot_mjcf.h"

namespace slamm::sim {

using robot::kArmDof;
using robot::RobotState;
using robot::Side;

namespace {

std::size_t index(Side s) { return static_cast<std::size_t>(s); }

}  // namespace

RobotState neutral_robot_state(const robot::RobotModel& model) {
  RobotState q;
  q.left = q.right = robot::baxter_neutral_configuration();
  for (Side s : robot::kSides) {
    const auto j = *model.joint_index(model.description().gripper(s).finger_joint);
    q.gripper[index(s)] = model.description().joints[j].limits.upper;
  }
  return q;
}

RobotJoints::Slot RobotJoints::slot(const mjModel& m, const std::string& joint) const {
  const std::string name = robot_joint_name(joint);
  const int j = mj_name2id(&m, mjOBJ_JOINT, name.c_str());
  const int a = mj_name2id(&m, mjOBJ_ACTUATOR, name.c_str());
  if (j < 0 || a < 0) throw std::runtime_error("MuJoCo model lacks joint or actuator " + name);
  return {m.jnt_qposadr[j], m.jnt_dofadr[j], a};
}

RobotJoints::RobotJoints(const mjModel& m, const robot::RobotModel& robot) {
  const robot::RobotDescription& d = robot.description();
  const auto add = [&](const std::string& joint) {
    const Slot s = slot(m, joint);
    dofs_.push_back(s.dof);
    return s;
  };
  for (Side s : robot::kSides) {
    for (std::size_t i = 0; i < kArmDof; ++i) arms_[index(s)][i] = add(d.arm(s).joints[i]);
    const robot::GripperDesc& g = d.gripper(s);
    finger_[index(s)] = add(g.finger_joint);
    mimic_[index(s)] = add(g.mimic_joint);
    const auto mj = *robot.joint_index(g.mimic_joint);
    mimic_rule_[index(s)] = d.joints[mj].mimic.value_or(robot::Mimic{g.finger_joint, 1, 0});
  }
  head_ = add(d.head.pan_joint);
}

RobotState RobotJoints::positions(const mjData& d) const {
  RobotState q;
  for (Side s : robot::kSides) {
    auto& arm = s == Side::left ? q.left : q.right;
    for (std::size_t i = 0; i < kArmDof; ++i)
      arm[static_cast<Eigen::Index>(i)] = d.qpos[arms_[index(s)][i].qpos];
    q.gripper[index(s)] = d.qpos[finger_[index(s)].qpos];
  }
  q.head_pan = d.qpos[head_.qpos];
  return q;
}

RobotState RobotJoints::velocities(const mjData& d) const {
  RobotState v;
  for (Side s : robot::kSides) {
    auto& arm = s == Side::left ? v.left : v.right;
    for (std::size_t i = 0; i < kArmDof; ++i)
      arm[static_cast<Eigen::Index>(i)] = d.qvel[arms_[index(s)][i].dof];
    v.gripper[index(s)] = d.qvel[finger_[index(s)].dof];
  }
  v.head_pan = d.qvel[head_.dof];
  return v;
}

void RobotJoints::set_positions(const RobotState& q, mjData& d) const {
  for (Side s : robot::kSides) {
    const auto& arm = s == Side::left ? q.left : q.right;
    for (std::size_t i = 0; i < kArmDof; ++i) {
      d.qpos[arms_[index(s)][i].qpos] = arm[static_cast<Eigen::Index>(i)];
      d.qvel[arms_[index(s)][i].dof] = 0;
    }
    const robot::Mimic& rule = mimic_rule_[index(s)];
    d.qpos[finger_[index(s)].qpos] = q.gripper[index(s)];
    d.qpos[mimic_[index(s)].qpos] = rule.multiplier * q.gripper[index(s)] + rule.offset;
    d.qvel[finger_[index(s)].dof] = d.qvel[mimic_[index(s)].dof] = 0;
  }
  d.qpos[head_.qpos] = q.head_pan;
  d.qvel[head_.dof] = 0;
}

void RobotJoints::set_position_targets(const RobotState& q, mjData& d) const {
  for (Side s : robot::kSides) {
    const auto& arm = s == Side::left ? q.left : q.right;
    for (std::size_t i = 0; i < kArmDof; ++i)
      d.ctrl[arms_[index(s)][i].actuator] = arm[static_cast<Eigen::Index>(i)];
    const robot::Mimic& rule = mimic_rule_[index(s)];
    d.ctrl[finger_[index(s)].actuator] = q.gripper[index(s)];
    d.ctrl[mimic_[index(s)].actuator] = rule.multiplier * q.gripper[index(s)] + rule.offset;
  }
  d.ctrl[head_.actuator] = q.head_pan;
}

void RobotJoints::apply_feedforward(const mjModel& m, const RobotTargets& targets, mjData& d) {
  acceleration_.assign(static_cast<std::size_t>(m.nv), 0.0);
  force_.resize(static_cast<std::size_t>(m.nv));
  const auto set = [&](const Slot& slot, double velocity, double acceleration) {
    d.qfrc_applied[slot.dof] += m.dof_damping[slot.dof] * velocity;
    acceleration_[static_cast<std::size_t>(slot.dof)] = acceleration;
  };
  for (int dof : dofs_) d.qfrc_applied[dof] = d.qfrc_bias[dof];
  for (Side s : robot::kSides) {
    const auto& v = s == Side::left ? targets.velocity.left : targets.velocity.right;
    const auto& a = s == Side::left ? targets.acceleration.left : targets.acceleration.right;
    for (std::size_t i = 0; i < kArmDof; ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      set(arms_[index(s)][i], v[e], a[e]);
    }
  }
  set(head_, targets.velocity.head_pan, targets.acceleration.head_pan);
  // The robot is one tree apart from the objects, so M's robot rows have no object columns.
  mj_mulM(&m, &d, force_.data(), acceleration_.data());
  for (int dof : dofs_) d.qfrc_applied[dof] += force_[static_cast<std::size_t>(dof)];
}

}  // namespace slamm::sim
