// The Baxter description: the embedded copy is the file in assets/, both arms are the same
// chain mirrored, the gripper's widths follow from its finger geometry, and every kind of
// malformed description fails with one line naming the file and the key.
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "robot/kinematics/description.h"
#include "robot/kinematics/embedded_description.h"
#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/robot_model.h"
#include "tests/support/temp_dir.h"

namespace slamm::robot {
namespace {

using nlohmann::json;

const std::string kAsset = std::string(SLAMM_SOURCE_DIR) + "/assets/robot/baxter.json";

json baxter_json() { return json::parse(embedded_baxter_json()); }

// Index of the joint named `name` in the document's joints array.
std::size_t joint_at(const json& doc, const std::string& name) {
  for (std::size_t i = 0; i < doc["joints"].size(); ++i) {
    if (doc["joints"][i]["name"] == name) return i;
  }
  ADD_FAILURE() << "no joint " << name;
  return 0;
}

TEST(RobotDescription, EmbeddedCopyIsTheAssetFile) {
  const RobotDescription from_file = load_description(kAsset);
  const RobotDescription embedded = baxter_description();
  EXPECT_EQ(from_file.source, kAsset);
  EXPECT_EQ(embedded.name, "baxter");
  ASSERT_EQ(from_file.joints.size(), embedded.joints.size());
  for (std::size_t i = 0; i < embedded.joints.size(); ++i) {
    EXPECT_EQ(from_file.joints[i].name, embedded.joints[i].name);
    EXPECT_TRUE(from_file.joints[i].origin.isApprox(embedded.joints[i].origin, 0.0))
        << embedded.joints[i].name;
  }
  // And the model builds from the loaded file as from the embedded one.
  EXPECT_NO_THROW(RobotModel{from_file});
}

TEST(RobotDescription, ArmsAreOneChainMirroredThroughTheSagittalPlane) {
  const RobotModel m = baxter_model();
  const ArmModel& l = m.arm(Side::left);
  const ArmModel& r = m.arm(Side::right);
  for (std::size_t i = 0; i < kArmDof; ++i) {
    EXPECT_TRUE(l.origins[i].isApprox(r.origins[i], 1e-15)) << l.joint_names[i];
    EXPECT_EQ(l.axes[i], r.axes[i]);
  }
  EXPECT_EQ(l.lower, r.lower);
  EXPECT_EQ(l.upper, r.upper);
  // Mirror y: the right mount is the left one reflected (position y -> -y, yaw -> -yaw).
  const Eigen::Matrix3d flip = Eigen::Vector3d(1, -1, 1).asDiagonal();
  EXPECT_TRUE(r.mount.translation().isApprox(flip * l.mount.translation(), 1e-15));
  EXPECT_TRUE(r.mount.linear().isApprox(flip * l.mount.linear() * flip, 1e-15));
  EXPECT_EQ(l.joint_names[0], "left_s0");
  EXPECT_EQ(r.joint_names[6], "right_w2");
  // baxter.md's limits: s0 +-1.70168, e1 -0.05..2.618, w1 -1.5708..2.094.
  EXPECT_DOUBLE_EQ(l.upper[0], 1.70168);
  EXPECT_DOUBLE_EQ(l.lower[3], -0.05);
  EXPECT_DOUBLE_EQ(l.upper[5], 2.094);
  EXPECT_DOUBLE_EQ(l.max_velocity[4], 4.0);
  EXPECT_DOUBLE_EQ(l.max_effort[1], 100.0);
}

TEST(RobotDescription, GripperWidthsFollowFromTheFingerBoxes) {
  const RobotModel m = baxter_model();
  const RobotDescription& d = m.description();
  for (Side s : kSides) {
    const GripperDesc& g = d.gripper(s);
    const auto finger_gap = [&](double q) {
      RobotState state;
      state.gripper[static_cast<std::size_t>(s)] = q;
      const auto poses = link_poses(m, state);
      const std::string side = to_string(s);
      const auto inner_face = [&](const std::string& finger, double toward_centre) {
        const std::size_t li = *m.link_index(side + "_gripper_" + finger + "_finger");
        const Box& box = std::get<Box>(d.links[li].collision.at(0));
        const Eigen::Vector3d face =
            box.pose.translation() + Eigen::Vector3d(0, toward_centre * box.size.y() / 2, 0);
        return (poses[*m.link_index(g.base)].inverse() * poses[li] * face).y();
      };
      return inner_face("l", -1) - inner_face("r", +1);
    };
    const JointDesc& finger = d.joints[*m.joint_index(g.finger_joint)];
    EXPECT_NEAR(finger_gap(finger.limits.lower), g.closed_width, 1e-6) << to_string(s);
    EXPECT_NEAR(finger_gap(finger.limits.upper), g.open_width, 1e-6) << to_string(s);
    EXPECT_NEAR(finger.limits.upper, 0.020833, 1e-12);
  }
}

TEST(RobotDescription, EveryArmLinkHasCollisionGeometry) {
  const RobotModel m = baxter_model();
  const RobotDescription& d = m.description();
  for (Side s : kSides) {
    const ArmModel& arm = m.arm(s);
    std::vector<std::string> links(arm.link_names.begin(), arm.link_names.end());
    links.push_back(arm.hand_link);
    links.push_back(d.gripper(s).base);
    for (const auto& name : links)
      EXPECT_FALSE(d.links[*m.link_index(name)].collision.empty()) << name;
  }
  // The head camera must see out of the head's own shape (the self-mask ray-traces it).
  const auto& head_box = std::get<Box>(d.links[*m.link_index("head")].collision.at(0));
  const Eigen::Vector3d cam_in_box = head_box.pose.inverse() * m.head().camera.translation();
  EXPECT_GT((cam_in_box.cwiseAbs() - head_box.size / 2).maxCoeff(), 0.0);
}

// A malformed description: one line, naming the file and the key, as std::runtime_error.
void expect_description_error(const std::function<void()>& fn, const std::string& file,
                              const std::string& key_and_problem) {
  try {
    fn();
    ADD_FAILURE() << "expected a DescriptionError mentioning " << key_and_problem;
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(dynamic_cast<const DescriptionError*>(&e), nullptr) << what;
    EXPECT_EQ(what.rfind(file + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(key_and_problem), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << "one line: " << what;
  }
}

struct Mutation {
  const char* what;
  std::function<void(json&)> edit;
  std::string expected;  // key and problem, as the message must contain them
};

TEST(RobotDescription, MalformedDescriptionsNameTheFileAndKey) {
  const json base = baxter_json();
  const std::size_t s1 = joint_at(base, "left_s1");
  const std::string s1_key = "joints[" + std::to_string(s1) + "] (left_s1)";
  const std::vector<Mutation> mutations = {
      {"wrong format", [](json& d) { d["format"] = "urdf"; },
       "format: expected \"slamm-robot-description/1\""},
      {"missing limit", [&](json& d) { d["joints"][s1].erase("limit"); },
       s1_key + ".limit: missing"},
      {"limit not a number", [&](json& d) { d["joints"][s1]["limit"]["lower"] = "-2"; },
       s1_key + ".limit.lower: expected a number"},
      {"lower above upper", [&](json& d) { d["joints"][s1]["limit"]["lower"] = 2.0; },
       s1_key + ".limit.lower: must be <= upper"},
      {"misspelt key", [&](json& d) { d["joints"][s1]["limits"] = json::object(); },
       s1_key + ".limits: unknown key"},
      {"axis not unit",
       [&](json& d) {
         d["joints"][s1]["axis"] = {0, 0, 2};
       },
       s1_key + ".axis: must be a unit vector"},
      {"short xyz",
       [&](json& d) {
         d["joints"][s1]["xyz"] = {0.069, 0};
       },
       s1_key + ".xyz: expected an array of 3 numbers"},
      {"unknown parent", [&](json& d) { d["joints"][s1]["parent"] = "nowhere"; },
       s1_key + ".parent: no link named \"nowhere\""},
      {"bad joint type", [&](json& d) { d["joints"][s1]["type"] = "continuous"; },
       s1_key + ".type: unknown joint type \"continuous\""},
      {"negative radius", [](json& d) { d["links"][9]["collision"][0]["radius"] = -0.06; },
       "links[9] (left_upper_shoulder).collision[0].radius: must be > 0"},
      {"unknown shape", [](json& d) { d["links"][9]["collision"][0]["type"] = "mesh"; },
       "links[9] (left_upper_shoulder).collision[0].type: unknown shape \"mesh\""},
      {"six arm joints", [](json& d) { d["arms"]["left"]["joints"].erase(6); },
       "arms.left.joints: expected 7 joint names"},
      {"missing arm", [](json& d) { d["arms"].erase("right"); }, "arms.right: missing"},
      {"arm out of order",
       [](json& d) { std::swap(d["arms"]["left"]["joints"][0], d["arms"]["left"]["joints"][1]); },
       "arms.left.joints[0]: left_s1's parent link left_upper_shoulder does not hang below base "
       "through fixed joints"},
      {"arm joint fixed", [](json& d) { d["arms"]["left"]["joints"][2] = "left_hand"; },
       "arms.left.joints[2]: joint \"left_hand\" is not revolute"},
      {"pan not revolute", [](json& d) { d["head"]["pan_joint"] = "left_gripper_l_finger_joint"; },
       "head.pan_joint: joint \"left_gripper_l_finger_joint\" is not revolute"},
      {"dh rows", [](json& d) { d["arms"]["right"]["dh"]["rows"].erase(0); },
       "arms.right.dh.rows: expected 7 rows"},
      {"gripper widths", [](json& d) { d["grippers"]["left"]["open_width"] = 0.01; },
       "grippers.left.closed_width: must be >= 0 and < open_width"},
      {"two parents",
       [](json& d) {
         d["joints"].push_back({{"name", "extra"},
                                {"type", "fixed"},
                                {"parent", "torso"},
                                {"child", "left_hand"},
                                {"xyz", {0, 0, 0}},
                                {"rpy", {0, 0, 0}}});
       },
       "(extra).child: link \"left_hand\" already has parent joint left_hand"},
      {"orphan link",
       [](json& d) {
         d["links"].push_back({{"name", "orphan"}});
       },
       "(orphan): not connected to the root \"base\""},
      {"duplicate link",
       [](json& d) {
         d["links"].push_back({{"name", "torso"}});
       },
       ".name: duplicate link \"torso\""},
  };
  for (const auto& m : mutations) {
    SCOPED_TRACE(m.what);
    json doc = base;
    m.edit(doc);
    expect_description_error([&] { RobotModel{parse_description(doc.dump(), "mutated.json")}; },
                             "mutated.json", m.expected);
  }
  expect_description_error([] { parse_description("{\"format\": ", "cut.json"); }, "cut.json",
                           "syntax: ");
  expect_description_error([] { parse_description("[1, 2]", "array.json"); }, "array.json",
                           "(document): expected an object");
}

TEST(RobotDescription, LoadingFromAPathNamesThatPath) {
  const test::TempDir dir;
  json doc = baxter_json();
  doc["joints"][joint_at(doc, "right_w1")]["limit"]["velocity"] = 0;
  const auto file = dir.write("bad_baxter.json", doc.dump(2));
  expect_description_error([&] { load_description(file); }, file.string(),
                           "(right_w1).limit.velocity: must be > 0");
  const auto missing = dir.path() / "absent.json";
  expect_description_error([&] { load_description(missing); }, missing.string(),
                           "(file): cannot open");
}

}  // namespace
}  // namespace slamm::robot
