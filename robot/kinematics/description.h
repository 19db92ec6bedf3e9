// The robot description: links with collision shapes, joints with URDF-style origins, axes
// and limits, and the named groups (arms, head, grippers) that the kinematics work on. Read
// from slamm's own JSON format (assets/robot/baxter.json documents every field in its
// "notes"); the default Baxter is compiled in, and any other file can be loaded by path.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace slamm::robot {

inline constexpr int kArmDof = 7;

enum class Side { left = 0, right = 1 };
inline constexpr std::array<Side, 2> kSides{Side::left, Side::right};
const char* to_string(Side side);

// A malformed description. The message is one line: "<file>: <key>: <problem>", with the key
// written as a path into the document (e.g. "joints[9] (left_s1).limit.lower").
class DescriptionError : public std::runtime_error {
 public:
  DescriptionError(const std::string& source, const std::string& key, const std::string& problem)
      : std::runtime_error(source + ": " + key + ": " + problem) {}
};

enum class JointType { fixed, revolute, prismatic };

struct JointLimits {
  double lower = 0, upper = 0;  // rad (m for prismatic)
  double velocity = 0;          // rad/s (m/s)
  double effort = 0;            // N m (N)
};

// A joint that follows another: q = multiplier * q_master + offset.
struct Mimic {
  std::string joint;
  double multiplier = 1, offset = 0;
};

struct JointDesc {
  std::string name;
  JointType type = JointType::fixed;
  std::string parent, child;  // link names
  // Parent link -> joint frame at q = 0; the child link frame is this times the motion
  // (rotation about / translation along `axis`, given in the joint frame).
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  JointLimits limits;  // not used for fixed joints
  std::optional<Mimic> mimic;
};

// Collision shapes, in their link's frame. A capsule is the set of points within `radius` of
// the segment from-to.
struct Capsule {
  Eigen::Vector3d from, to;
  double radius = 0;
};
struct Box {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // link -> box centre
  Eigen::Vector3d size;                                    // full edge lengths
};
struct Sphere {
  Eigen::Vector3d centre;
  double radius = 0;
};
using CollisionShape = std::variant<Capsule, Box, Sphere>;

struct LinkDesc {
  std::string name;
  std::vector<CollisionShape> collision;
};

// One row of a standard (distal) Denavit-Hartenberg table:
// A_i = Rz(theta_i) Tz(d) Tx(a) Rx(alpha), theta_i = q_i + theta_offset.
struct DhRow {
  double d = 0, a = 0, alpha = 0, theta_offset = 0;
};

// The published DH model of one arm: frame 0 = parent link * offset, frame 7 = tool link.
struct DhDesc {
  std::string parent;
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();
  std::string tool;
  std::array<DhRow, kArmDof> rows{};
};

struct ArmDesc {
  std::array<std::string, kArmDof> joints;  // base to tip
  std::string hand;                         // the link baxter.md's published FK refers to
  std::string endpoint;                     // the gripper's tool frame (IK's default target)
  DhDesc dh;
};

struct GripperDesc {
  std::string type;          // "electric_parallel"
  std::string base;          // link
  std::string finger_joint;  // prismatic, the one commanded
  std::string mimic_joint;   // prismatic, mimics finger_joint
  double finger_length = 0;
  double closed_width = 0, open_width = 0;  // gap between the fingers at the stroke's ends
};

struct HeadDesc {
  std::string pan_joint;
  std::string camera;          // link, URDF convention
  std::string camera_optical;  // link, x right, y down, z forward
  // Link: the RGB-D sensor slamm records with (optical axes), fixed to the head. Not the
  // URDF's head camera: that one looks over the table.
  std::string rgbd_optical;
};

struct RobotDescription {
  std::string source;  // file path, or "embedded assets/robot/baxter.json": named in errors
  std::string name;
  std::string root;  // the base frame every pose is given in
  std::vector<LinkDesc> links;
  std::vector<JointDesc> joints;
  std::array<ArmDesc, 2> arms;  // indexed by Side
  std::array<GripperDesc, 2> grippers;
  HeadDesc head;

  const ArmDesc& arm(Side s) const { return arms[static_cast<std::size_t>(s)]; }
  const GripperDesc& gripper(Side s) const { return grippers[static_cast<std::size_t>(s)]; }
};

// Parses and checks a description: JSON syntax, every key's type and range, unknown keys,
// unique names and that every name refers to something that exists. Structural checks (the
// joints form a tree, each arm is a serial chain) are RobotModel's.
RobotDescription parse_description(std::string_view json, const std::string& source);
RobotDescription load_description(const std::filesystem::path& file);
// The compiled-in assets/robot/baxter.json.
RobotDescription baxter_description();

}  // namespace slamm::robot
