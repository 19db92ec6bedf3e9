#include "host/sim/sim_primitives.h"

#include <cmath>
#include <numbers>

#include "host/sim/sim_hash.h"

namespace slamm {
namespace {

using gpu::vec4;

void set_rows(vec4 (&rows)[3], const sim::Pose& T) {
  const Eigen::Matrix4d m = T.matrix();
  for (int r = 0; r < 3; ++r) {
    rows[r] = vec4(static_cast<float>(m(r, 0)), static_cast<float>(m(r, 1)),
                   static_cast<float>(m(r, 2)), static_cast<float>(m(r, 3)));
  }
}

vec4 linear(const sim::Rgb& c, double w) {
  return vec4(srgb_to_linear(c.x()), srgb_to_linear(c.y()), srgb_to_linear(c.z()),
              static_cast<float>(w));
}

void set_appearance(gpu::SimPrimitive& p, const sim::Appearance& a) {
  if (!a.texture) {
    p.texture = SLAMM_SIM_PLAIN;
    p.colour0 = linear(a.color, 0);
    p.colour1 = p.colour0;
    return;
  }
  const sim::ProceduralTexture& t = *a.texture;
  switch (t.kind) {
    case sim::ProceduralTexture::Kind::kChecker:
      p.texture = SLAMM_SIM_CHECKER;
      break;
    case sim::ProceduralTexture::Kind::kStripes:
      p.texture = SLAMM_SIM_STRIPES;
      break;
    case sim::ProceduralTexture::Kind::kNoise:
      p.texture = SLAMM_SIM_NOISE;
      break;
  }
  p.colour0 = linear(t.colors[0], t.scale);
  p.colour1 = linear(t.colors[1], t.angle_deg * std::numbers::pi / 180.0);
}

std::uint32_t gpu_kind(RenderShapeKind k) {
  switch (k) {
    case RenderShapeKind::box:
      return SLAMM_SIM_BOX;
    case RenderShapeKind::cylinder:
      return SLAMM_SIM_CYLINDER;
    case RenderShapeKind::sphere:
      return SLAMM_SIM_SPHERE;
    case RenderShapeKind::capsule:
      return SLAMM_SIM_CAPSULE;
    case RenderShapeKind::plane:
      return SLAMM_SIM_PLANE;
  }
  return SLAMM_SIM_BOX;
}

vec4 size_of(const RenderShape& s) {
  const auto f = [](double v) { return static_cast<float>(v); };
  switch (s.kind) {
    case RenderShapeKind::box:
      return vec4(f(s.half_extents.x()), f(s.half_extents.y()), f(s.half_extents.z()), 0);
    case RenderShapeKind::cylinder:
    case RenderShapeKind::capsule:
      return vec4(f(s.radius), f(s.half_length), 0, 0);
    case RenderShapeKind::sphere:
      return vec4(f(s.radius), 0, 0, 0);
    case RenderShapeKind::plane:
      return vec4(0);
  }
  return vec4(0);
}

// World-frame bounding sphere for the render pass's tile culling, a hair larger than the shape
// so that float rounding in the shader's test never culls a surface a ray touches.
vec4 bounds_of(const RenderShape& s) {
  double r = -1;
  switch (s.kind) {
    case RenderShapeKind::box:
      r = s.half_extents.norm();
      break;
    case RenderShapeKind::cylinder:
      r = std::hypot(s.radius, s.half_length);
      break;
    case RenderShapeKind::sphere:
      r = s.radius;
      break;
    case RenderShapeKind::capsule:
      r = s.radius + s.half_length;
      break;
    case RenderShapeKind::plane:
      return vec4(0, 0, 0, -1);
  }
  const Eigen::Vector3d c = s.T_world_shape.translation();
  return vec4(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()),
              static_cast<float>(r * (1 + 1e-4) + 1e-5));
}

}  // namespace

float srgb_to_linear(float c) {
  return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

std::vector<gpu::SimPrimitive> pack_primitives(const RenderWorld& world) {
  std::vector<gpu::SimPrimitive> out;
  out.reserve(world.shapes.size() + world.decals.size());
  for (const RenderShape& s : world.shapes) {
    gpu::SimPrimitive p{};
    set_rows(p.local_from_world, s.T_world_shape.inverse());
    p.size = size_of(s);
    p.bounds = bounds_of(s);
    set_appearance(p, s.appearance);
    p.kind = gpu_kind(s.kind);
    p.id = s.id;
    p.flags = s.decal_target ? SLAMM_SIM_DECAL_TARGET : 0u;
    out.push_back(p);
  }
  for (const RenderDecal& d : world.decals) {
    gpu::SimPrimitive p{};
    set_rows(p.local_from_world, d.T_world_decal.inverse());
    p.size = vec4(static_cast<float>(d.half_size.x()), static_cast<float>(d.half_size.y()), 0, 0);
    set_appearance(p, d.appearance);
    p.bounds = vec4(0, 0, 0, -1);
    p.kind = SLAMM_SIM_DECAL;
    p.id = d.id;
    out.push_back(p);
  }
  return out;
}

std::vector<gpu::SimLight> pack_lights(const RenderWorld& world) {
  std::vector<gpu::SimLight> out;
  for (const sim::Light& l : world.lights) {
    const vec4 colour(l.color.x(), l.color.y(), l.color.z(), 0);
    if (l.kind == sim::Light::Kind::kDirectional) {
      const Eigen::Vector3d to_light = -l.direction.normalized();
      out.push_back(
          {colour, vec4(static_cast<float>(to_light.x()), static_cast<float>(to_light.y()),
                        static_cast<float>(to_light.z()), 0)});
    } else if (l.kind == sim::Light::Kind::kPoint) {
      out.push_back(
          {colour, vec4(static_cast<float>(l.position.x()), static_cast<float>(l.position.y()),
                        static_cast<float>(l.position.z()), 1)});
    }
  }
  return out;
}

Eigen::Vector3f ambient_light(const RenderWorld& world) {
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (const sim::Light& l : world.lights) {
    if (l.kind == sim::Light::Kind::kAmbient) sum += l.color;
  }
  return sum;
}

gpu::SimRenderPush make_render_push(const RenderWorld& world, const Intrinsics& k,
                                    const sim::Pose& T_world_camera) {
  gpu::SimRenderPush p{};
  set_rows(p.world_from_camera, T_world_camera);
  p.intrinsics = vec4(k.fx, k.fy, k.cx, k.cy);
  const Eigen::Vector3f a = ambient_light(world);
  p.ambient = vec4(a.x(), a.y(), a.z(), 0);
  p.image_size =
      gpu::uvec2(static_cast<std::uint32_t>(k.width), static_cast<std::uint32_t>(k.height));
  p.primitive_count = static_cast<std::uint32_t>(world.shapes.size());
  p.decal_count = static_cast<std::uint32_t>(world.decals.size());
  p.light_count = static_cast<std::uint32_t>(pack_lights(world).size());
  p.texture_seed = sim_hash::texture_seed(world.seed);
  return p;
}

gpu::SimNoisePush make_noise_push(const sim::Camera& camera, std::uint64_t seed,
                                  std::uint32_t frame_index) {
  const sim::DepthNoise& n = camera.noise;
  const auto f = [](double v) { return static_cast<float>(v); };
  gpu::SimNoisePush p{};
  p.image_size = gpu::uvec2(static_cast<std::uint32_t>(camera.width),
                            static_cast<std::uint32_t>(camera.height));
  p.seed = gpu::uvec2(static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32));
  p.frame_index = frame_index;
  p.effects = (n.quantization.enabled ? SLAMM_SIM_NOISE_QUANTIZATION : 0u) |
              (n.axial.enabled ? SLAMM_SIM_NOISE_AXIAL : 0u) |
              (n.grazing.enabled ? SLAMM_SIM_NOISE_GRAZING : 0u) |
              (n.edges.enabled ? SLAMM_SIM_NOISE_EDGES : 0u);
  p.step_at_1m = f(n.quantization.step_at_1m);
  p.sigma_min = f(n.axial.sigma_min);
  p.sigma_z2 = f(n.axial.sigma_z2);
  p.z_min = f(n.axial.z_min);
  p.grazing_start_deg = f(n.grazing.start_deg);
  p.grazing_end_deg = f(n.grazing.end_deg);
  p.edge_jump = f(n.edges.depth_jump);
  p.edge_width = n.edges.width_px;
  p.edge_probability = f(n.edges.probability);
  p.min_depth = f(camera.min_depth);
  p.max_depth = f(camera.max_depth);
  return p;
}

}  // namespace slamm
