// The observation side of a scene file: the head camera with its noise model, and the lights.
#include <fmt/format.h>

#include "robot/sim/scene_fields.h"

namespace slamm::sim {
namespace {

DepthNoise parse_noise(const JsonNode& node) {
  const JsonObject obj(node, {"quantization", "axial", "grazing", "edges"});
  DepthNoise n;
  {
    const JsonObject q(obj.required("quantization"), {"enabled", "step_at_1m"});
    n.quantization.enabled = q.required("enabled").boolean();
    n.quantization.step_at_1m = q.required("step_at_1m").non_negative();
  }
  {
    const JsonObject a(obj.required("axial"), {"enabled", "sigma_min", "sigma_z2", "z_min"});
    n.axial.enabled = a.required("enabled").boolean();
    n.axial.sigma_min = a.required("sigma_min").non_negative();
    n.axial.sigma_z2 = a.required("sigma_z2").non_negative();
    n.axial.z_min = a.required("z_min").non_negative();
  }
  {
    const JsonObject g(obj.required("grazing"), {"enabled", "start_deg", "end_deg"});
    n.grazing.enabled = g.required("enabled").boolean();
    n.grazing.start_deg = g.required("start_deg").in_range(0, 90);
    const JsonNode end = g.required("end_deg");
    n.grazing.end_deg = end.in_range(0, 90);
    if (n.grazing.end_deg <= n.grazing.start_deg) end.fail("must exceed start_deg");
  }
  {
    const JsonObject e(obj.required("edges"), {"enabled", "depth_jump", "width_px", "probability"});
    n.edges.enabled = e.required("enabled").boolean();
    n.edges.depth_jump = e.required("depth_jump").positive();
    n.edges.width_px = e.required("width_px").positive_int();
    n.edges.probability = e.required("probability").in_range(0, 1);
  }
  return n;
}

}  // namespace

Camera parse_camera(const JsonNode& node) {
  const JsonObject obj(node,
                       {"width", "height", "fps", "intrinsics", "depth_range", "mount", "noise"});
  Camera c;
  c.width = obj.required("width").positive_int();
  c.height = obj.required("height").positive_int();
  c.fps = obj.required("fps").positive();
  {
    const JsonObject k(obj.required("intrinsics"), {"fx", "fy", "cx", "cy"});
    c.fx = k.required("fx").positive();
    c.fy = k.required("fy").positive();
    c.cx = k.required("cx").in_range(0, c.width);
    c.cy = k.required("cy").in_range(0, c.height);
  }
  {
    const JsonNode range = obj.required("depth_range");
    const auto r = range.array(2);
    c.min_depth = r[0].positive();
    c.max_depth = r[1].positive();
    if (c.max_depth <= c.min_depth) r[1].fail("the far limit must exceed the near one");
  }
  // Where the camera sits is the robot's (its description's head.rgbd_optical): the planner
  // and the real robot need it without a scene, and two copies disagreed before.
  if (const auto mount = obj.optional("mount")) {
    mount->fail("the head camera's mount is the robot description's (head.rgbd_optical in "
                "assets/robot/baxter.json), not the scene's: remove it");
  }
  c.noise = parse_noise(obj.required("noise"));
  return c;
}

Light parse_light(const JsonNode& node) {
  const JsonObject obj(node, {"type", "color", "direction", "position"});
  Light l;
  const JsonNode type = obj.required("type");
  const std::string name = type.string();
  l.color = parse_color(obj.required("color"));
  const auto no_key = [&](const char* key, const char* why) {
    if (const auto extra = obj.optional(key))
      extra->fail(fmt::format("{} light has no {}", name, why));
  };
  if (name == "ambient") {
    l.kind = Light::Kind::kAmbient;
    no_key("direction", "direction");
    no_key("position", "position");
  } else if (name == "directional") {
    l.kind = Light::Kind::kDirectional;
    const JsonNode dir = obj.required("direction");
    l.direction = dir.vec3();
    if (l.direction.norm() < 1e-9) dir.fail("must not be zero");
    l.direction.normalize();
    no_key("position", "position (it is at infinity)");
  } else if (name == "point") {
    l.kind = Light::Kind::kPoint;
    l.position = obj.required("position").vec3();
    no_key("direction", "direction");
  } else {
    type.fail("'" + name + "' is not a light type (ambient, directional, point)");
  }
  return l;
}

}  // namespace slamm::sim
