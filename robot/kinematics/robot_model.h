// The immutable robot model built from a description (Pinocchio's split: this Model is
// read-only; algorithms are free functions in forward_kinematics.h, jacobian.h, ik.h). Building
// it checks the structure: the joints form one tree from the root, each arm is a serial chain
// of its 7 revolute joints joined by fixed joints only, the hand, endpoint and cameras hang off
// their chains through fixed joints.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robot/kinematics/description.h"

namespace slamm::robot {

using JointVector = Eigen::Matrix<double, kArmDof, 1>;

// The published DH chain of one arm, anchored in the base frame.
struct DhChain {
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // base -> DH frame 0
  std::array<DhRow, kArmDof> rows{};
  std::string tool;  // the link DH frame 7 stands for
};

// One arm as a flat chain, every transform precomputed (fixed joints folded in).
struct ArmModel {
  Side side = Side::left;
  std::array<std::string, kArmDof> joint_names;
  std::array<std::string, kArmDof> link_names;              // child link of each joint
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();  // base -> parent link of joint 0
  // Previous link (the mount for joint 0) -> joint frame at q = 0; the joint turns about
  // axes[i], given in that frame, and its child link frame is origins[i] * R(axes[i], q_i).
  std::array<Eigen::Isometry3d, kArmDof> origins;
  std::array<Eigen::Vector3d, kArmDof> axes;
  JointVector lower, upper, max_velocity, max_effort;
  Eigen::Isometry3d hand = Eigen::Isometry3d::Identity();      // last link -> hand link
  Eigen::Isometry3d endpoint = Eigen::Isometry3d::Identity();  // last link -> gripper endpoint
  std::string hand_link, endpoint_link;
  DhChain dh;
};

struct HeadModel {
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // base -> pan joint frame at 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  JointLimits limits;
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();          // head link -> camera
  Eigen::Isometry3d camera_optical = Eigen::Isometry3d::Identity();  // head link -> optical
  Eigen::Isometry3d rgbd_optical = Eigen::Isometry3d::Identity();    // head link -> RGB-D
};

class RobotModel {
 public:
  // Throws DescriptionError naming the description's source and the offending key.
  explicit RobotModel(RobotDescription description);

  const RobotDescription& description() const noexcept { return description_; }
  const ArmModel& arm(Side s) const noexcept { return arms_[static_cast<std::size_t>(s)]; }
  const HeadModel& head() const noexcept { return head_; }

  // The tree, for poses of every link (self-mask, simulator): links and joints keep the
  // description's order; joints_in_tree_order() lists joint indices parents-first.
  std::size_t link_count() const noexcept { return description_.links.size(); }
  std::optional<std::size_t> link_index(std::string_view name) const;
  std::optional<std::size_t> joint_index(std::string_view name) const;
  const std::vector<std::size_t>& joints_in_tree_order() const noexcept { return tree_order_; }
  std::size_t parent_link(std::size_t joint) const { return joint_parent_[joint]; }
  std::size_t child_link(std::size_t joint) const { return joint_child_[joint]; }
  // Index of the joint a mimic joint follows (the joint itself when it mimics nothing).
  std::size_t mimic_master(std::size_t joint) const { return mimic_master_[joint]; }

 private:
  // Transform from `from` to `to` where `to` hangs below `from` through fixed joints only.
  std::optional<Eigen::Isometry3d> fixed_path(std::size_t from, std::size_t to) const;
  void build_tree();
  ArmModel build_arm(Side side) const;
  HeadModel build_head() const;
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;

  RobotDescription description_;
  std::vector<std::size_t> joint_parent_, joint_child_, mimic_master_, tree_order_;
  std::vector<std::optional<std::size_t>> parent_joint_;  // per link
  std::array<ArmModel, 2> arms_;
  HeadModel head_;
};

// The embedded Baxter, parsed and checked (a fresh copy per call: no global state).
RobotModel baxter_model();

// baxter_interface's neutral arm pose [s0..w2] (baxter.md section 4).
JointVector baxter_neutral_configuration();

}  // namespace slamm::robot
