#include "robot/sim/robot_mjcf.h"

#include <fmt/format.h>

#include <iterator>
#include <stdexcept>
#include <variant>

#include "robot/sim/mjcf_format.h"

namespace slamm::sim {
namespace {

using robot::JointDesc;
using robot::JointType;
using robot::RobotDescription;
using robot::RobotModel;

struct GeomWriter {
  const RobotPhysicsOptions& options;
  bool finger = false;  // a finger link's geom: its contacts take finger_condim

  std::string common() const {
    return fmt::format("contype=\"{}\" conaffinity=\"{}\" density=\"{}\" {}{} rgba=\"{}\"",
                       kRobotContype, kRobotConaffinity, options.density,
                       mjcf::friction(options.friction),
                       finger ? fmt::format(" condim=\"{}\"", options.finger_condim) : std::string(),
                       "0.75 0.12 0.12 1");
  }
  std::string operator()(const robot::Capsule& c) const {
    if ((c.to - c.from).norm() < 1e-9) {
      return fmt::format("type=\"sphere\" size=\"{}\" pos=\"{}\" {}", c.radius, mjcf::vec(c.from),
                         common());
    }
    return fmt::format("type=\"capsule\" size=\"{}\" fromto=\"{} {}\" {}", c.radius,
                       mjcf::vec(c.from), mjcf::vec(c.to), common());
  }
  std::string operator()(const robot::Box& b) const {
    return fmt::format("type=\"box\" size=\"{}\" {} {}", mjcf::vec(b.size / 2),
                       mjcf::placement(b.pose), common());
  }
  std::string operator()(const robot::Sphere& s) const {
    return fmt::format("type=\"sphere\" size=\"{}\" pos=\"{}\" {}", s.radius, mjcf::vec(s.centre),
                       common());
  }
};

bool is_finger_joint(const RobotDescription& d, const std::string& joint) {
  for (const robot::GripperDesc& g : d.grippers) {
    if (g.finger_joint == joint || g.mimic_joint == joint) return true;
  }
  return false;
}

class BodyWriter {
 public:
  BodyWriter(const RobotModel& model, const RobotPhysicsOptions& options)
      : model_(model), options_(options), children_(model.link_count()) {
    for (std::size_t j : model.joints_in_tree_order()) children_[model.parent_link(j)].push_back(j);
  }

  // One link and, nested inside it, everything below it. `joint` is the link's parent joint
  // (nullopt for the root).
  void write(std::string& xml, std::size_t link, std::optional<std::size_t> joint,
             const Pose& placement, int depth) const {
    const RobotDescription& d = model_.description();
    const std::string pad(static_cast<std::size_t>(2 * depth), ' ');
    const robot::LinkDesc& l = d.links[link];
    auto out = std::back_inserter(xml);
    fmt::format_to(out, "{}<body name=\"{}\" {}>\n", pad, robot_body_name(l.name),
                   mjcf::placement(placement));
    if (joint) {
      const JointDesc& jd = d.joints[*joint];
      if (jd.type != JointType::fixed) {
        const JointServo servo = *joint_servo(model_, *joint, options_);
        fmt::format_to(out,
                       "{}  <joint name=\"{}\" type=\"{}\" axis=\"{}\" range=\"{} {}\" "
                       "damping=\"{}\" armature=\"{}\"/>\n",
                       pad, robot_joint_name(jd.name),
                       jd.type == JointType::revolute ? "hinge" : "slide", mjcf::vec(jd.axis),
                       jd.limits.lower, jd.limits.upper, servo.damping, servo.armature);
      }
    }
    const GeomWriter geom{options_, joint && is_finger_joint(d, d.joints[*joint].name)};
    for (std::size_t i = 0; i < l.collision.size(); ++i) {
      fmt::format_to(out, "{}  <geom name=\"{}/{}\" {}/>\n", pad, robot_body_name(l.name), i,
                     std::visit(geom, l.collision[i]));
    }
    for (std::size_t j : children_[link]) {
      write(xml, model_.child_link(j), j, d.joints[j].origin, depth + 1);
    }
    fmt::format_to(out, "{}</body>\n", pad);
  }

 private:
  const RobotModel& model_;
  const RobotPhysicsOptions& options_;
  std::vector<std::vector<std::size_t>> children_;  // joints whose parent is each link
};

}  // namespace

std::string robot_body_name(const std::string& link) { return "robot/" + link; }
std::string robot_joint_name(const std::string& joint) { return "robot/" + joint; }

std::optional<JointServo> joint_servo(const RobotModel& model, std::size_t joint,
                                      const RobotPhysicsOptions& options) {
  const RobotDescription& d = model.description();
  const JointDesc& jd = d.joints.at(joint);
  if (jd.type == JointType::fixed) return std::nullopt;
  for (robot::Side s : robot::kSides) {
    const auto& names = d.arm(s).joints;
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == jd.name) return options.arm[i];
    }
  }
  if (jd.name == d.head.pan_joint) return options.head;
  if (is_finger_joint(d, jd.name)) return options.finger;
  // A movable joint nobody commands would flop under gravity: the simulator refuses it.
  throw std::invalid_argument(d.source + ": joint " + jd.name +
                              " is neither an arm, head nor gripper joint: no servo for it");
}

std::string robot_bodies_mjcf(const RobotModel& model, const Pose& T_world_base,
                              const RobotPhysicsOptions& options) {
  const RobotDescription& d = model.description();
  std::string xml;
  BodyWriter(model, options).write(xml, *model.link_index(d.root), std::nullopt, T_world_base, 2);
  return xml;
}

std::string robot_actuators_mjcf(const RobotModel& model, const RobotPhysicsOptions& options) {
  const RobotDescription& d = model.description();
  std::string xml;
  for (std::size_t j : model.joints_in_tree_order()) {
    const JointDesc& jd = d.joints[j];
    const auto servo = joint_servo(model, j, options);
    if (!servo) continue;
    // Mimic joints get their own actuator, driven by the simulator to the mimic rule's target:
    // as stiff as the master, with no soft equality constraint to tune.
    fmt::format_to(std::back_inserter(xml),
                   "    <position name=\"{}\" joint=\"{}\" kp=\"{}\" ctrlrange=\"{} {}\" "
                   "forcerange=\"{} {}\"/>\n",
                   robot_joint_name(jd.name), robot_joint_name(jd.name), servo->kp, jd.limits.lower,
                   jd.limits.upper, -jd.limits.effort, jd.limits.effort);
  }
  return xml;
}

}  // namespace slamm::sim
