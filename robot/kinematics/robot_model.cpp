#include "robot/kinematics/robot_model.h"

#include <deque>

namespace slamm::robot {

RobotModel::RobotModel(RobotDescription description) : description_(std::move(description)) {
  build_tree();
  for (Side s : kSides) arms_[static_cast<std::size_t>(s)] = build_arm(s);
  head_ = build_head();
}

void RobotModel::fail(const std::string& key, const std::string& problem) const {
  throw DescriptionError(description_.source, key, problem);
}

std::optional<std::size_t> RobotModel::link_index(std::string_view name) const {
  for (std::size_t i = 0; i < description_.links.size(); ++i) {
    if (description_.links[i].name == name) return i;
  }
  return std::nullopt;
}

std::optional<std::size_t> RobotModel::joint_index(std::string_view name) const {
  for (std::size_t i = 0; i < description_.joints.size(); ++i) {
    if (description_.joints[i].name == name) return i;
  }
  return std::nullopt;
}

void RobotModel::build_tree() {
  const auto& joints = description_.joints;
  const auto joint_key = [&](std::size_t i) {
    return "joints[" + std::to_string(i) + "] (" + joints[i].name + ")";
  };
  parent_joint_.assign(description_.links.size(), std::nullopt);
  for (std::size_t i = 0; i < joints.size(); ++i) {
    // parse_description has checked that these names exist.
    joint_parent_.push_back(*link_index(joints[i].parent));
    joint_child_.push_back(*link_index(joints[i].child));
    auto& slot = parent_joint_[joint_child_[i]];
    if (slot)
      fail(joint_key(i) + ".child",
           "link \"" + joints[i].child + "\" already has parent joint " + joints[*slot].name);
    slot = i;
    mimic_master_.push_back(joints[i].mimic ? *joint_index(joints[i].mimic->joint) : i);
  }
  const std::size_t root = *link_index(description_.root);
  if (parent_joint_[root])
    fail(joint_key(*parent_joint_[root]) + ".child",
         "the root link \"" + description_.root + "\" cannot be a child");
  // Breadth-first from the root: every joint whose parent is placed can be placed next.
  std::vector<bool> placed(description_.links.size(), false);
  placed[root] = true;
  std::deque<std::size_t> frontier{root};
  while (!frontier.empty()) {
    const std::size_t link = frontier.front();
    frontier.pop_front();
    for (std::size_t j = 0; j < joints.size(); ++j) {
      if (joint_parent_[j] != link) continue;
      tree_order_.push_back(j);
      placed[joint_child_[j]] = true;
      frontier.push_back(joint_child_[j]);
    }
  }
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (!placed[i])
      fail("links[" + std::to_string(i) + "] (" + description_.links[i].name + ")",
           "not connected to the root \"" + description_.root + "\"");
  }
}

std::optional<Eigen::Isometry3d> RobotModel::fixed_path(std::size_t from, std::size_t to) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (std::size_t link = to; link != from;) {
    const auto joint = parent_joint_[link];
    if (!joint || description_.joints[*joint].type != JointType::fixed) return std::nullopt;
    t = description_.joints[*joint].origin * t;
    link = joint_parent_[*joint];
  }
  return t;
}

ArmModel RobotModel::build_arm(Side side) const {
  const ArmDesc& desc = description_.arm(side);
  const std::string key = std::string("arms.") + to_string(side);
  const std::size_t root = *link_index(description_.root);
  ArmModel arm;
  arm.side = side;
  std::size_t previous_link = root;
  for (std::size_t i = 0; i < kArmDof; ++i) {
    const std::size_t j = *joint_index(desc.joints[i]);
    const JointDesc& jd = description_.joints[j];
    const auto pre = fixed_path(previous_link, joint_parent_[j]);
    if (!pre) {
      fail(key + ".joints[" + std::to_string(i) + "]",
           jd.name + "'s parent link " + jd.parent + " does not hang below " +
               description_.links[previous_link].name + " through fixed joints");
    }
    if (jd.mimic) fail(key + ".joints[" + std::to_string(i) + "]", jd.name + " is a mimic joint");
    if (i == 0) {
      arm.mount = *pre;
      arm.origins[i] = jd.origin;
    } else {
      arm.origins[i] = *pre * jd.origin;
    }
    arm.axes[i] = jd.axis;
    arm.joint_names[i] = jd.name;
    arm.link_names[i] = jd.child;
    const auto e = static_cast<Eigen::Index>(i);
    arm.lower[e] = jd.limits.lower;
    arm.upper[e] = jd.limits.upper;
    arm.max_velocity[e] = jd.limits.velocity;
    arm.max_effort[e] = jd.limits.effort;
    previous_link = joint_child_[j];
  }
  const auto below_last = [&](const std::string& link, const std::string& k) {
    const auto t = fixed_path(previous_link, *link_index(link));
    if (!t)
      fail(key + "." + k, "\"" + link + "\" does not hang below " +
                              description_.links[previous_link].name + " through fixed joints");
    return *t;
  };
  arm.hand = below_last(desc.hand, "hand");
  arm.endpoint = below_last(desc.endpoint, "endpoint");
  arm.hand_link = desc.hand;
  arm.endpoint_link = desc.endpoint;
  const auto dh_parent = fixed_path(root, *link_index(desc.dh.parent));
  if (!dh_parent) fail(key + ".dh.parent", "\"" + desc.dh.parent + "\" must be fixed to the root");
  arm.dh = {*dh_parent * desc.dh.offset, desc.dh.rows, desc.dh.tool};
  return arm;
}

HeadModel RobotModel::build_head() const {
  const HeadDesc& desc = description_.head;
  const std::size_t root = *link_index(description_.root);
  const std::size_t j = *joint_index(desc.pan_joint);
  const JointDesc& jd = description_.joints[j];
  HeadModel head;
  const auto pre = fixed_path(root, joint_parent_[j]);
  if (!pre)
    fail("head.pan_joint", jd.name + "'s parent link " + jd.parent + " must be fixed to the root");
  head.origin = *pre * jd.origin;
  head.axis = jd.axis;
  head.limits = jd.limits;
  const auto camera = fixed_path(joint_child_[j], *link_index(desc.camera));
  if (!camera)
    fail("head.camera",
         "\"" + desc.camera + "\" does not hang below " + jd.child + " through fixed joints");
  const auto optical = fixed_path(joint_child_[j], *link_index(desc.camera_optical));
  if (!optical)
    fail("head.camera_optical", "\"" + desc.camera_optical + "\" does not hang below " + jd.child +
                                    " through fixed joints");
  const auto rgbd = fixed_path(joint_child_[j], *link_index(desc.rgbd_optical));
  if (!rgbd)
    fail("head.rgbd_optical", "\"" + desc.rgbd_optical + "\" does not hang below " + jd.child +
                                  " through fixed joints");
  head.camera = *camera;
  head.camera_optical = *optical;
  head.rgbd_optical = *rgbd;
  return head;
}

RobotModel baxter_model() { return RobotModel(baxter_description()); }

JointVector baxter_neutral_configuration() {
  JointVector q;
  q << 0.0, -0.55, 0.0, 0.75, 0.0, 1.26, 0.0;
  return q;
}

}  // namespace slamm::robot
