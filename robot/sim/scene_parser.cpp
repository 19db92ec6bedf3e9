#include "robot/sim/scene_parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "robot/sim/scene_checks.h"
#include "robot/sim/scene_error.h"
#include "robot/sim/scene_fields.h"
#include "robot/sim/shape_geometry.h"

namespace slamm::sim {
namespace {

// Names become MJCF names and file names of exported models: keep them to a safe alphabet.
std::string parse_name(const JsonNode& node) {
  const std::string name = node.string();
  const bool ok =
      !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [](char c) {
        return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
               c == '_' || c == '-';
      });
  if (!ok) node.fail("'" + name + "' must be 1-64 letters, digits, '_' or '-'");
  return name;
}

// {"position": [x, y], "yaw_deg" | "quaternion"}: a place on the table top. Tables and decals
// lie flat, so they take a yaw only.
Pose parse_planar_pose(const JsonNode& node, bool allow_quaternion) {
  const JsonObject obj = allow_quaternion ? JsonObject(node, {"position", "yaw_deg", "quaternion"})
                                          : JsonObject(node, {"position", "yaw_deg"});
  Pose T = Pose::Identity();
  const Eigen::Vector2d xy = obj.required("position").vec2();
  T.translation() = Eigen::Vector3d(xy.x(), xy.y(), 0);
  T.linear() = parse_orientation(obj).toRotationMatrix();
  return T;
}

Table parse_table(const JsonNode& node) {
  const JsonObject obj(node,
                       {"size", "height", "thickness", "pose", "color", "texture", "friction"});
  Table t;
  const auto size = obj.required("size").array(2);
  for (int i = 0; i < 2; ++i) {
    // Below 20 cm the fixed legs (table_boxes) would not fit under the top.
    const JsonNode& s = size[static_cast<std::size_t>(i)];
    t.size[i] = s.positive();
    if (t.size[i] < 0.2) s.fail(fmt::format("must be at least 0.2 m (is {})", t.size[i]));
  }
  t.height = obj.required("height").positive();
  const JsonNode thickness = obj.required("thickness");
  t.thickness = thickness.positive();
  if (t.thickness >= t.height) thickness.fail("must be less than the table's height");
  t.T_world_table = parse_planar_pose(obj.required("pose"), false);
  t.T_world_table.translation().z() = t.height;
  t.appearance = parse_appearance(obj);
  t.friction = obj.required("friction").positive();
  return t;
}

Part parse_part(const JsonNode& node, const Appearance& inherited) {
  const JsonObject obj(node, {"shape", "size", "pose", "color", "texture"});
  Part p;
  if (obj.required("shape").string() == "compound") {
    obj.required("shape").fail("a part must be a box, cylinder, sphere or capsule");
  }
  p.shape = parse_shape(obj);
  p.T_object_part = parse_spatial_pose(obj.required("pose"));
  p.appearance = obj.has("color") || obj.has("texture") ? parse_appearance(obj) : inherited;
  return p;
}

SceneObject parse_object(const JsonNode& node, const Table& table) {
  const JsonObject obj(node, {"name", "description", "shape", "size", "parts", "pose", "color",
                              "texture", "mass", "friction"});
  SceneObject o;
  o.name = parse_name(obj.required("name"));
  if (const auto d = obj.optional("description")) d->string();
  const Appearance appearance = parse_appearance(obj);
  if (obj.required("shape").string() == "compound") {
    if (const auto size = obj.optional("size"))
      size->fail("a compound object takes its size from its parts");
    const auto parts = obj.required("parts").array();
    if (parts.empty()) obj.required("parts").fail("needs at least one part");
    for (const JsonNode& part : parts) o.parts.push_back(parse_part(part, appearance));
  } else {
    if (const auto parts = obj.optional("parts")) parts->fail("only a compound object has parts");
    o.parts.push_back({parse_shape(obj), Pose::Identity(), appearance});
  }
  o.mass = obj.required("mass").positive();
  o.friction = obj.required("friction").positive();
  // Objects start resting on the table: lift the frame until the lowest point touches the top.
  o.T_world_object = parse_planar_pose(obj.required("pose"), true);
  o.T_world_object.translation().z() = table.height - lowest_z(o, o.T_world_object);
  return o;
}

Decal parse_decal(const JsonNode& node, const Table& table) {
  const JsonObject obj(node, {"name", "description", "size", "pose", "color", "texture"});
  Decal d;
  d.name = parse_name(obj.required("name"));
  if (const auto text = obj.optional("description")) text->string();
  const auto size = obj.required("size").array(2);
  d.size = {size[0].positive(), size[1].positive()};
  // Like every pose in the file, x, y and yaw are in the world; the decal lies on the top.
  d.T_world_decal = parse_planar_pose(obj.required("pose"), false);
  d.T_world_decal.translation().z() = table.height;
  d.appearance = parse_appearance(obj);
  return d;
}

Scene parse_root(const JsonNode& root) {
  const JsonObject obj(
      root, {"description", "seed", "table", "objects", "decals", "robot", "camera", "lights"});
  Scene s;
  if (const auto d = obj.optional("description")) d->string();
  s.seed = obj.required("seed").unsigned_int();
  s.table = parse_table(obj.required("table"));
  for (const JsonNode& o : obj.required("objects").array())
    s.objects.push_back(parse_object(o, s.table));
  for (const JsonNode& d : obj.required("decals").array())
    s.decals.push_back(parse_decal(d, s.table));
  {
    const JsonObject robot(obj.required("robot"), {"torso_pose"});
    s.T_world_torso = parse_spatial_pose(robot.required("torso_pose"));
  }
  s.camera = parse_camera(obj.required("camera"));
  for (const JsonNode& l : obj.required("lights").array()) s.lights.push_back(parse_light(l));
  return s;
}

}  // namespace

Scene parse_scene(std::string_view json_text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json_text.begin(), json_text.end());
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's message already gives line and column; keep it to one line.
    std::string what = e.what();
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw SceneError(source, "", "not valid JSON: " + what);
  }
  Scene scene = parse_root(JsonNode(doc, "", source));
  scene.source = source;
  check_scene(scene);
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(path.string(), "", "cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(path.string(), "", "cannot be read");
  return parse_scene(text.str(), path.string());
}

Scene default_scene() { return parse_scene(default_scene_json(), kDefaultSceneName); }

}  // namespace slamm::sim
