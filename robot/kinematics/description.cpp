#include "robot/kinematics/description.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "robot/kinematics/embedded_description.h"
#include "robot/kinematics/transforms.h"

namespace slamm::robot {

const char* to_string(Side side) { return side == Side::left ? "left" : "right"; }

namespace {

using nlohmann::json;

constexpr std::string_view kFormat = "slamm-robot-description/1";

// Reads one document, naming the key path of anything wrong in the error it throws.
class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& key, std::string problem) const {
    std::replace(problem.begin(), problem.end(), '\n', ' ');  // one-line errors, always
    throw DescriptionError(source_, key, problem);
  }

  static std::string child(const std::string& path, std::string_view key) {
    return path.empty() ? std::string(key) : path + "." + std::string(key);
  }
  static std::string item(const std::string& path, std::size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

  const json& object(const json& j, const std::string& path) const {
    if (!j.is_object()) fail(path, "expected an object");
    return j;
  }
  const json& array(const json& j, const std::string& path) const {
    if (!j.is_array()) fail(path, "expected an array");
    return j;
  }
  // obj[key], which must be present.
  const json& at(const json& obj, std::string_view key, const std::string& path) const {
    const auto it = obj.find(key);
    if (it == obj.end()) fail(child(path, key), "missing");
    return *it;
  }
  // Catches misspelt keys, which would otherwise fall back to a default silently.
  void only(const json& obj, std::initializer_list<std::string_view> keys,
            const std::string& path) const {
    for (const auto& [key, value] : obj.items()) {
      if (std::find(keys.begin(), keys.end(), key) == keys.end())
        fail(child(path, key), "unknown key");
    }
  }
  std::string text(const json& j, const std::string& path) const {
    if (!j.is_string() || j.get<std::string>().empty()) fail(path, "expected a non-empty string");
    return j.get<std::string>();
  }
  double number(const json& j, const std::string& path) const {
    if (!j.is_number()) fail(path, "expected a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path, "expected a finite number");
    return v;
  }
  double positive(const json& j, const std::string& path) const {
    const double v = number(j, path);
    if (!(v > 0)) fail(path, "must be > 0");
    return v;
  }
  Eigen::Vector3d vec3(const json& j, const std::string& path) const {
    if (!j.is_array() || j.size() != 3) fail(path, "expected an array of 3 numbers");
    return {number(j[0], item(path, 0)), number(j[1], item(path, 1)), number(j[2], item(path, 2))};
  }
  Eigen::Isometry3d origin(const json& obj, const std::string& path) const {
    return origin_transform(vec3(at(obj, "xyz", path), child(path, "xyz")),
                            vec3(at(obj, "rpy", path), child(path, "rpy")));
  }

 private:
  const std::string& source_;
};

CollisionShape read_shape(const Reader& r, const json& j, const std::string& path) {
  r.object(j, path);
  const std::string type = r.text(r.at(j, "type", path), Reader::child(path, "type"));
  const auto field = [&](std::string_view key) -> const json& { return r.at(j, key, path); };
  const auto key = [&](std::string_view k) { return Reader::child(path, k); };
  if (type == "capsule") {
    r.only(j, {"type", "from", "to", "radius"}, path);
    return Capsule{r.vec3(field("from"), key("from")), r.vec3(field("to"), key("to")),
                   r.positive(field("radius"), key("radius"))};
  }
  if (type == "box") {
    r.only(j, {"type", "xyz", "rpy", "size"}, path);
    const Eigen::Vector3d size = r.vec3(field("size"), key("size"));
    if (!(size.minCoeff() > 0)) r.fail(key("size"), "every edge must be > 0");
    return Box{r.origin(j, path), size};
  }
  if (type == "sphere") {
    r.only(j, {"type", "xyz", "radius"}, path);
    return Sphere{r.vec3(field("xyz"), key("xyz")), r.positive(field("radius"), key("radius"))};
  }
  r.fail(key("type"), "unknown shape \"" + type + "\" (capsule, box or sphere)");
}

LinkDesc read_link(const Reader& r, const json& j, std::string path) {
  r.object(j, path);
  LinkDesc link{r.text(r.at(j, "name", path), Reader::child(path, "name")), {}};
  path += " (" + link.name + ")";
  r.only(j, {"name", "collision"}, path);
  if (const auto it = j.find("collision"); it != j.end()) {
    const std::string cpath = Reader::child(path, "collision");
    r.array(*it, cpath);
    for (std::size_t i = 0; i < it->size(); ++i)
      link.collision.push_back(read_shape(r, (*it)[i], Reader::item(cpath, i)));
  }
  return link;
}

JointLimits read_limits(const Reader& r, const json& j, const std::string& path) {
  r.object(j, path);
  r.only(j, {"lower", "upper", "velocity", "effort"}, path);
  JointLimits l;
  l.lower = r.number(r.at(j, "lower", path), Reader::child(path, "lower"));
  l.upper = r.number(r.at(j, "upper", path), Reader::child(path, "upper"));
  l.velocity = r.positive(r.at(j, "velocity", path), Reader::child(path, "velocity"));
  l.effort = r.number(r.at(j, "effort", path), Reader::child(path, "effort"));
  if (!(l.lower <= l.upper)) r.fail(Reader::child(path, "lower"), "must be <= upper");
  if (l.effort < 0) r.fail(Reader::child(path, "effort"), "must be >= 0");
  return l;
}

JointDesc read_joint(const Reader& r, const json& j, std::string path) {
  r.object(j, path);
  JointDesc joint;
  joint.name = r.text(r.at(j, "name", path), Reader::child(path, "name"));
  path += " (" + joint.name + ")";  // "joints[9] (left_s1).limit": findable in the file
  r.only(j, {"name", "type", "parent", "child", "xyz", "rpy", "axis", "limit", "mimic"}, path);
  const std::string type = r.text(r.at(j, "type", path), Reader::child(path, "type"));
  if (type == "fixed")
    joint.type = JointType::fixed;
  else if (type == "revolute")
    joint.type = JointType::revolute;
  else if (type == "prismatic")
    joint.type = JointType::prismatic;
  else
    r.fail(Reader::child(path, "type"),
           "unknown joint type \"" + type + "\" (fixed, revolute or prismatic)");
  joint.parent = r.text(r.at(j, "parent", path), Reader::child(path, "parent"));
  joint.child = r.text(r.at(j, "child", path), Reader::child(path, "child"));
  joint.origin = r.origin(j, path);
  if (joint.type == JointType::fixed) {
    for (const char* k : {"axis", "limit", "mimic"}) {
      if (j.contains(k)) r.fail(Reader::child(path, k), "not allowed on a fixed joint");
    }
    return joint;
  }
  joint.axis = r.vec3(r.at(j, "axis", path), Reader::child(path, "axis"));
  if (std::abs(joint.axis.norm() - 1.0) > 1e-6)
    r.fail(Reader::child(path, "axis"), "must be a unit vector");
  joint.limits = read_limits(r, r.at(j, "limit", path), Reader::child(path, "limit"));
  if (const auto it = j.find("mimic"); it != j.end()) {
    const std::string mpath = Reader::child(path, "mimic");
    r.object(*it, mpath);
    r.only(*it, {"joint", "multiplier", "offset"}, mpath);
    joint.mimic =
        Mimic{r.text(r.at(*it, "joint", mpath), Reader::child(mpath, "joint")),
              r.number(r.at(*it, "multiplier", mpath), Reader::child(mpath, "multiplier")),
              r.number(r.at(*it, "offset", mpath), Reader::child(mpath, "offset"))};
  }
  return joint;
}

ArmDesc read_arm(const Reader& r, const json& j, const std::string& path) {
  r.object(j, path);
  r.only(j, {"joints", "hand", "endpoint", "dh"}, path);
  ArmDesc arm;
  const std::string jpath = Reader::child(path, "joints");
  const json& names = r.array(r.at(j, "joints", path), jpath);
  if (names.size() != kArmDof)
    r.fail(jpath, "expected " + std::to_string(kArmDof) + " joint names");
  for (std::size_t i = 0; i < kArmDof; ++i)
    arm.joints[i] = r.text(names[i], Reader::item(jpath, i));
  arm.hand = r.text(r.at(j, "hand", path), Reader::child(path, "hand"));
  arm.endpoint = r.text(r.at(j, "endpoint", path), Reader::child(path, "endpoint"));

  const std::string dpath = Reader::child(path, "dh");
  const json& dh = r.object(r.at(j, "dh", path), dpath);
  r.only(dh, {"parent", "xyz", "rpy", "tool", "rows"}, dpath);
  arm.dh.parent = r.text(r.at(dh, "parent", dpath), Reader::child(dpath, "parent"));
  arm.dh.offset = r.origin(dh, dpath);
  arm.dh.tool = r.text(r.at(dh, "tool", dpath), Reader::child(dpath, "tool"));
  const std::string rpath = Reader::child(dpath, "rows");
  const json& rows = r.array(r.at(dh, "rows", dpath), rpath);
  if (rows.size() != kArmDof) r.fail(rpath, "expected " + std::to_string(kArmDof) + " rows");
  for (std::size_t i = 0; i < kArmDof; ++i) {
    const std::string p = Reader::item(rpath, i);
    r.object(rows[i], p);
    r.only(rows[i], {"d", "a", "alpha", "theta_offset"}, p);
    arm.dh.rows[i] = {r.number(r.at(rows[i], "d", p), Reader::child(p, "d")),
                      r.number(r.at(rows[i], "a", p), Reader::child(p, "a")),
                      r.number(r.at(rows[i], "alpha", p), Reader::child(p, "alpha")),
                      r.number(r.at(rows[i], "theta_offset", p), Reader::child(p, "theta_offset"))};
  }
  return arm;
}

GripperDesc read_gripper(const Reader& r, const json& j, const std::string& path) {
  r.object(j, path);
  r.only(j,
         {"type", "base", "finger_joint", "mimic_joint", "finger_length", "closed_width",
          "open_width"},
         path);
  const auto key = [&](std::string_view k) { return Reader::child(path, k); };
  GripperDesc g;
  g.type = r.text(r.at(j, "type", path), key("type"));
  if (g.type != "electric_parallel")
    r.fail(key("type"), "unknown gripper type \"" + g.type + "\" (electric_parallel)");
  g.base = r.text(r.at(j, "base", path), key("base"));
  g.finger_joint = r.text(r.at(j, "finger_joint", path), key("finger_joint"));
  g.mimic_joint = r.text(r.at(j, "mimic_joint", path), key("mimic_joint"));
  g.finger_length = r.positive(r.at(j, "finger_length", path), key("finger_length"));
  g.closed_width = r.number(r.at(j, "closed_width", path), key("closed_width"));
  g.open_width = r.number(r.at(j, "open_width", path), key("open_width"));
  if (!(g.closed_width >= 0 && g.closed_width < g.open_width))
    r.fail(key("closed_width"), "must be >= 0 and < open_width");
  return g;
}

// Checks that every name the groups and joints use refers to a link or joint of the right kind.
void check_references(const Reader& r, const RobotDescription& d) {
  std::set<std::string> links;
  for (std::size_t i = 0; i < d.links.size(); ++i) {
    if (!links.insert(d.links[i].name).second)
      r.fail(Reader::item("links", i) + ".name", "duplicate link \"" + d.links[i].name + "\"");
  }
  const auto need_link = [&](const std::string& name, const std::string& key) {
    if (!links.contains(name)) r.fail(key, "no link named \"" + name + "\"");
  };
  need_link(d.root, "root");
  std::set<std::string> joint_names;
  for (std::size_t i = 0; i < d.joints.size(); ++i) {
    const JointDesc& jd = d.joints[i];
    const std::string path = Reader::item("joints", i) + " (" + jd.name + ")";
    if (!joint_names.insert(jd.name).second) r.fail(path + ".name", "duplicate joint");
    need_link(jd.parent, path + ".parent");
    need_link(jd.child, path + ".child");
  }
  const auto find_joint = [&](const std::string& name) -> const JointDesc* {
    for (const auto& jd : d.joints) {
      if (jd.name == name) return &jd;
    }
    return nullptr;
  };
  const auto need_joint = [&](const std::string& name, JointType type,
                              const std::string& key) -> const JointDesc& {
    const JointDesc* jd = find_joint(name);
    if (!jd) r.fail(key, "no joint named \"" + name + "\"");
    if (jd->type != type)
      r.fail(key, "joint \"" + name + "\" is not " +
                      (type == JointType::revolute ? "revolute" : "prismatic"));
    return *jd;
  };
  for (std::size_t i = 0; i < d.joints.size(); ++i) {
    const JointDesc& jd = d.joints[i];
    if (!jd.mimic) continue;
    const std::string key = Reader::item("joints", i) + " (" + jd.name + ").mimic.joint";
    const JointDesc* master = find_joint(jd.mimic->joint);
    if (!master || master->type == JointType::fixed || master->mimic)
      r.fail(key, "\"" + jd.mimic->joint + "\" is not a movable joint that mimics nothing");
  }
  for (Side s : kSides) {
    const std::string path = std::string("arms.") + to_string(s);
    const ArmDesc& arm = d.arm(s);
    for (std::size_t i = 0; i < kArmDof; ++i)
      need_joint(arm.joints[i], JointType::revolute, Reader::item(path + ".joints", i));
    need_link(arm.hand, path + ".hand");
    need_link(arm.endpoint, path + ".endpoint");
    need_link(arm.dh.parent, path + ".dh.parent");
    need_link(arm.dh.tool, path + ".dh.tool");
    const std::string gpath = std::string("grippers.") + to_string(s);
    const GripperDesc& g = d.gripper(s);
    need_link(g.base, gpath + ".base");
    need_joint(g.finger_joint, JointType::prismatic, gpath + ".finger_joint");
    const JointDesc& mimic =
        need_joint(g.mimic_joint, JointType::prismatic, gpath + ".mimic_joint");
    if (!mimic.mimic || mimic.mimic->joint != g.finger_joint)
      r.fail(gpath + ".mimic_joint", "\"" + g.mimic_joint + "\" does not mimic " + g.finger_joint);
  }
  need_joint(d.head.pan_joint, JointType::revolute, "head.pan_joint");
  need_link(d.head.camera, "head.camera");
  need_link(d.head.camera_optical, "head.camera_optical");
  need_link(d.head.rgbd_optical, "head.rgbd_optical");
}

// Reads {"left": ..., "right": ...} into an array indexed by Side.
template <class T, class ReadOne>
std::array<T, 2> read_sides(const Reader& r, const json& doc, const std::string& key,
                            ReadOne read_one) {
  const json& obj = r.object(r.at(doc, key, ""), key);
  r.only(obj, {"left", "right"}, key);
  std::array<T, 2> out;
  for (Side s : kSides)
    out[static_cast<std::size_t>(s)] =
        read_one(r, r.at(obj, to_string(s), key), key + "." + to_string(s));
  return out;
}

}  // namespace

RobotDescription parse_description(std::string_view text, const std::string& source) {
  const Reader r(source);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    r.fail("syntax", e.what());
  }
  r.object(doc, "(document)");
  r.only(doc, {"format", "name", "notes", "root", "links", "joints", "arms", "head", "grippers"},
         "");
  if (r.text(r.at(doc, "format", ""), "format") != kFormat)
    r.fail("format", "expected \"" + std::string(kFormat) + "\"");

  RobotDescription d;
  d.source = source;
  d.name = r.text(r.at(doc, "name", ""), "name");
  d.root = r.text(r.at(doc, "root", ""), "root");
  const json& links = r.array(r.at(doc, "links", ""), "links");
  for (std::size_t i = 0; i < links.size(); ++i)
    d.links.push_back(read_link(r, links[i], Reader::item("links", i)));
  const json& joints = r.array(r.at(doc, "joints", ""), "joints");
  for (std::size_t i = 0; i < joints.size(); ++i)
    d.joints.push_back(read_joint(r, joints[i], Reader::item("joints", i)));
  d.arms = read_sides<ArmDesc>(r, doc, "arms", read_arm);
  d.grippers = read_sides<GripperDesc>(r, doc, "grippers", read_gripper);
  const json& head = r.object(r.at(doc, "head", ""), "head");
  r.only(head, {"pan_joint", "camera", "camera_optical", "rgbd_optical"}, "head");
  d.head = {r.text(r.at(head, "pan_joint", "head"), "head.pan_joint"),
            r.text(r.at(head, "camera", "head"), "head.camera"),
            r.text(r.at(head, "camera_optical", "head"), "head.camera_optical"),
            r.text(r.at(head, "rgbd_optical", "head"), "head.rgbd_optical")};
  check_references(r, d);
  return d;
}

RobotDescription load_description(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw DescriptionError(file.string(), "(file)", "cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_description(text.str(), file.string());
}

RobotDescription baxter_description() {
  return parse_description(embedded_baxter_json(), "embedded assets/robot/baxter.json");
}

}  // namespace slamm::robot
