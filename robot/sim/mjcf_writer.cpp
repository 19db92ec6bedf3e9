#include "robot/sim/mjcf_writer.h"

#include <fmt/format.h>

#include <iterator>

#include "robot/sim/mjcf_format.h"
#include "robot/sim/shape_geometry.h"

namespace slamm::sim {
namespace {

using mjcf::friction;
using mjcf::placement;
using mjcf::vec;

std::string rgba(const Appearance& a) {
  return fmt::format("rgba=\"{} {} {} 1\"", a.color.x(), a.color.y(), a.color.z());
}

// MuJoCo sizes: half extents; radius and half height; radius; radius and half the length of
// the capsule's cylindrical section.
std::string geom_shape(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::kBox:
      return fmt::format("type=\"box\" size=\"{}\"", vec(s.extents / 2));
    case ShapeKind::kCylinder:
      return fmt::format("type=\"cylinder\" size=\"{} {}\"", s.radius, s.length / 2);
    case ShapeKind::kSphere:
      return fmt::format("type=\"sphere\" size=\"{}\"", s.radius);
    case ShapeKind::kCapsule:
      return fmt::format("type=\"capsule\" size=\"{} {}\"", s.radius, s.length / 2 - s.radius);
  }
  return {};
}

void write_object(std::string& xml, const SceneObject& o) {
  double total_volume = 0;
  for (const Part& p : o.parts) total_volume += volume(p.shape);
  const std::string name = object_body_name(o.name);
  fmt::format_to(std::back_inserter(xml),
                 "    <body name=\"{}\" {}>\n      <freejoint name=\"{}\"/>\n", name,
                 placement(o.T_world_object), name);
  for (std::size_t i = 0; i < o.parts.size(); ++i) {
    const Part& p = o.parts[i];
    // Mass by volume: parts of one object are taken to be of one material.
    fmt::format_to(
        std::back_inserter(xml), "      <geom name=\"{}/{}\" {} {} mass=\"{}\" {} {}/>\n", name, i,
        geom_shape(p.shape), placement(p.T_object_part), o.mass * volume(p.shape) / total_volume,
        friction(o.friction), rgba(p.appearance));
  }
  xml += "    </body>\n";
}

}  // namespace

std::string object_body_name(const std::string& object_name) { return "object/" + object_name; }

std::string scene_to_mjcf(const Scene& scene, const robot::RobotModel& robot,
                          const PhysicsOptions& options) {
  std::string xml;
  auto out = std::back_inserter(xml);
  fmt::format_to(out, "<mujoco model=\"slamm_scene\">\n");
  xml += "  <compiler angle=\"radian\" autolimits=\"true\"/>\n";
  // Three choices, each measured on the default scene (2 s at rest, then a centred +x poke of
  // each object):
  // - multiccd gives a cylinder's flat end several contact points on the table box instead of
  //   one; without it the yellow button rocks and walks off the table within 2 s.
  // - Elliptic friction cones: with MuJoCo's default pyramidal cone, a centred push slid the
  //   symmetric button and figure 16-22 mm sideways; elliptic keeps them within 0.01 mm.
  // - Harder contacts (solimp 0.99 0.999 0.5 mm, default solref): objects settle 8-20 um into
  //   the table instead of 75-220 um, and then stay put.
  fmt::format_to(out,
                 "  <option timestep=\"{}\" gravity=\"0 0 -9.81\" cone=\"elliptic\">\n"
                 "    <flag multiccd=\"enable\"/>\n  </option>\n"
                 "  <default><geom solimp=\"0.99 0.999 0.0005\"/></default>\n",
                 options.timestep);
  xml += "  <worldbody>\n";
  fmt::format_to(
      out, "    <geom name=\"{}\" type=\"plane\" size=\"0 0 0.05\" rgba=\"0.4 0.4 0.4 1\"/>\n",
      kFloorGeomName);
  const auto boxes = table_boxes(scene.table);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    fmt::format_to(out, "    <geom name=\"table/{}\" type=\"box\" size=\"{}\" {} {} {}/>\n",
                   i == 0 ? std::string("top") : fmt::format("leg{}", i - 1),
                   vec(boxes[i].extents / 2), placement(boxes[i].T_world_box),
                   friction(scene.table.friction), rgba(scene.table.appearance));
  }
  for (const SceneObject& o : scene.objects) write_object(xml, o);
  xml += robot_bodies_mjcf(robot, scene.T_world_torso, options.robot);
  xml += "  </worldbody>\n  <actuator>\n";
  xml += robot_actuators_mjcf(robot, options.robot);
  xml += "  </actuator>\n</mujoco>\n";
  return xml;
}

}  // namespace slamm::sim
