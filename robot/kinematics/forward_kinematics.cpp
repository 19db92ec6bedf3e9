#include "robot/kinematics/forward_kinematics.h"

namespace slamm::robot {

namespace {

Eigen::Isometry3d joint_motion(JointType type, const Eigen::Vector3d& axis, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (type == JointType::revolute)
    m.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  else if (type == JointType::prismatic)
    m.translation() = q * axis;
  return m;
}

}  // namespace

ArmFrames arm_frames(const ArmModel& arm, const JointVector& q) {
  ArmFrames f;
  Eigen::Isometry3d t = arm.mount;
  for (int i = 0; i < kArmDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    t = t * arm.origins[k] * joint_motion(JointType::revolute, arm.axes[k], q[i]);
    f.links[k] = t;
  }
  f.hand = t * arm.hand;
  f.endpoint = t * arm.endpoint;
  return f;
}

Eigen::Isometry3d tool_pose(const ArmModel& arm, const JointVector& q,
                            const Eigen::Isometry3d& tool) {
  Eigen::Isometry3d t = arm.mount;
  for (int i = 0; i < kArmDof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    t = t * arm.origins[k] * joint_motion(JointType::revolute, arm.axes[k], q[i]);
  }
  return t * tool;
}

Eigen::Isometry3d head_camera_pose(const HeadModel& head, double pan) {
  return head.origin * joint_motion(JointType::revolute, head.axis, pan) * head.camera;
}

Eigen::Isometry3d head_camera_optical_pose(const HeadModel& head, double pan) {
  return head.origin * joint_motion(JointType::revolute, head.axis, pan) * head.camera_optical;
}

Eigen::Isometry3d head_rgbd_pose(const HeadModel& head, double pan) {
  return head.origin * joint_motion(JointType::revolute, head.axis, pan) * head.rgbd_optical;
}

std::vector<Eigen::Isometry3d> link_poses(const RobotModel& model, const RobotState& state) {
  const RobotDescription& d = model.description();
  std::vector<double> q(d.joints.size(), 0.0);
  for (Side s : kSides) {
    const auto k = static_cast<std::size_t>(s);
    const JointVector& qs = s == Side::left ? state.left : state.right;
    for (std::size_t i = 0; i < kArmDof; ++i)
      q[*model.joint_index(d.arm(s).joints[i])] = qs[static_cast<int>(i)];
    q[*model.joint_index(d.gripper(s).finger_joint)] = state.gripper[k];
  }
  q[*model.joint_index(d.head.pan_joint)] = state.head_pan;
  for (std::size_t j = 0; j < q.size(); ++j) {
    if (const auto& m = d.joints[j].mimic)
      q[j] = m->multiplier * q[model.mimic_master(j)] + m->offset;
  }
  std::vector<Eigen::Isometry3d> poses(d.links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t j : model.joints_in_tree_order()) {
    const JointDesc& jd = d.joints[j];
    poses[model.child_link(j)] =
        poses[model.parent_link(j)] * jd.origin * joint_motion(jd.type, jd.axis, q[j]);
  }
  return poses;
}

RobotState interpolate(const RobotState& a, const RobotState& b, double f) {
  RobotState s;
  s.left = a.left + f * (b.left - a.left);
  s.right = a.right + f * (b.right - a.right);
  s.head_pan = a.head_pan + f * (b.head_pan - a.head_pan);
  for (std::size_t k = 0; k < 2; ++k) s.gripper[k] = a.gripper[k] + f * (b.gripper[k] - a.gripper[k]);
  return s;
}

}  // namespace slamm::robot
