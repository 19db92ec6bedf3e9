#include "robot/sim/scene_fields.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace slamm::sim {
namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

ProceduralTexture parse_texture(const JsonNode& node) {
  const JsonObject obj(node, {"type", "colors", "scale", "angle_deg"});
  ProceduralTexture t;
  const JsonNode type = obj.required("type");
  const std::string name = type.string();
  if (name == "checker") {
    t.kind = ProceduralTexture::Kind::kChecker;
  } else if (name == "stripes") {
    t.kind = ProceduralTexture::Kind::kStripes;
  } else if (name == "noise") {
    t.kind = ProceduralTexture::Kind::kNoise;
  } else {
    type.fail("'" + name + "' is not a texture type (checker, stripes, noise)");
  }
  const auto colors = obj.required("colors").array(2);
  t.colors = {parse_color(colors[0]), parse_color(colors[1])};
  t.scale = obj.required("scale").positive();
  if (const auto angle = obj.optional("angle_deg")) t.angle_deg = angle->number();
  return t;
}

}  // namespace

Rgb parse_color(const JsonNode& node) {
  if (node.raw().is_string()) {
    const std::string s = node.string();
    Rgb c;
    if (s.size() != 7 || s[0] != '#')
      node.fail("'" + s + "' is not a colour (#rrggbb or [r, g, b])");
    for (int i = 0; i < 3; ++i) {
      const int hi = hex_digit(s[static_cast<std::size_t>(1 + 2 * i)]);
      const int lo = hex_digit(s[static_cast<std::size_t>(2 + 2 * i)]);
      if (hi < 0 || lo < 0) node.fail("'" + s + "' is not a colour (#rrggbb or [r, g, b])");
      c[i] = static_cast<float>(hi * 16 + lo) / 255.0f;
    }
    return c;
  }
  const auto a = node.array(3);
  return Rgb(static_cast<float>(a[0].in_range(0, 1)), static_cast<float>(a[1].in_range(0, 1)),
             static_cast<float>(a[2].in_range(0, 1)));
}

Appearance parse_appearance(const JsonObject& obj) {
  Appearance a;
  if (obj.one_of({"color", "texture"}) == 0) {
    a.color = parse_color(obj.required("color"));
  } else {
    a.texture = parse_texture(obj.required("texture"));
    a.color = (a.texture->colors[0] + a.texture->colors[1]) / 2;
  }
  return a;
}

Eigen::Quaterniond parse_orientation(const JsonObject& pose) {
  if (pose.one_of({"yaw_deg", "quaternion"}) == 0) {
    const double yaw = pose.required("yaw_deg").number() * std::numbers::pi / 180;
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
  }
  const JsonNode node = pose.required("quaternion");
  const auto a = node.array(4);
  Eigen::Quaterniond q(a[0].number(), a[1].number(), a[2].number(), a[3].number());
  // Text rounding leaves a quaternion slightly off unit; anything further is a mistake (often
  // x, y, z, w order or an unnormalised axis).
  if (std::abs(q.norm() - 1) > 1e-3) {
    node.fail(fmt::format("must be a unit quaternion [w, x, y, z] (norm is {:.4g})", q.norm()));
  }
  return q.normalized();
}

Pose parse_spatial_pose(const JsonNode& node) {
  const JsonObject obj(node, {"position", "yaw_deg", "quaternion"});
  Pose T = Pose::Identity();
  T.translation() = obj.required("position").vec3();
  T.linear() = parse_orientation(obj).toRotationMatrix();
  return T;
}

Shape parse_shape(const JsonObject& obj) {
  Shape s;
  const JsonNode kind = obj.required("shape");
  const std::string name = kind.string();
  const JsonNode size = obj.required("size");
  if (name == "box") {
    s.kind = ShapeKind::kBox;
    const auto a = size.array(3);
    s.extents = {a[0].positive(), a[1].positive(), a[2].positive()};
  } else if (name == "cylinder" || name == "capsule") {
    s.kind = name == "cylinder" ? ShapeKind::kCylinder : ShapeKind::kCapsule;
    const auto a = size.array(2);  // [radius, length]
    s.radius = a[0].positive();
    s.length = a[1].positive();
    if (s.kind == ShapeKind::kCapsule && s.length <= 2 * s.radius) {
      a[1].fail(
          fmt::format("a capsule's end-to-end length must exceed its diameter {}", 2 * s.radius));
    }
  } else if (name == "sphere") {
    s.kind = ShapeKind::kSphere;
    s.radius = size.array(1)[0].positive();
  } else {
    kind.fail("'" + name + "' is not a shape (box, cylinder, sphere, capsule, compound)");
  }
  return s;
}

}  // namespace slamm::sim
