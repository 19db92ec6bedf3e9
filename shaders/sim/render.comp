#version 460
// The simulated head camera (DESIGN.md section 3, sim): per pixel, ray-trace the scene's analytic
// primitives (floor, table, objects, the robot's link collision shapes; shaders/include/
// sim_render.h) from the camera and write the ideal image: depth (camera z, metres; 0 = miss),
// RGBA8 (Lambert shading of the surface's albedo under ambient, directional and point lights,
// no shadows), the instance mask (ids as sim_render.h documents) and the cosine between the
// surface normal and the view ray (the depth noise pass drops grazing pixels with it).
// Decals recolour the table top where they lie; they have no geometry.
// Each workgroup first culls the primitives against its tile's frustum by their bounding
// spheres, into a bit set in shared memory that keeps the buffer's order (so that which of two
// equally near surfaces wins does not depend on the culling); each pixel then tests only those.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#include "slamm_workgroup.glsl"
#include "sim_intersect.glsl"
#include "sim_texture.glsl"

layout(push_constant) uniform PushBlock { SimRenderPush p; };
layout(std430, binding = 0) readonly buffer Primitives { SimPrimitive prims[]; };
layout(std430, binding = 1) readonly buffer Lights { SimLight lights[]; };
layout(std430, binding = 2) writeonly buffer Depth { float depth[]; };
layout(std430, binding = 3) writeonly buffer Colour { uint rgba[]; };
layout(std430, binding = 4) writeonly buffer Mask { uint mask[]; };
layout(std430, binding = 5) writeonly buffer Incidence { float incidence[]; };

shared uint s_visible[SLAMM_SIM_CULL_CAPACITY / 32u];

vec3 to_local(SimPrimitive prim, vec3 x) {
  const vec4 h = vec4(x, 1.0);
  return vec3(dot(prim.local_from_world[0], h), dot(prim.local_from_world[1], h),
              dot(prim.local_from_world[2], h));
}
vec3 rotate_to_local(SimPrimitive prim, vec3 v) {
  return vec3(dot(prim.local_from_world[0].xyz, v), dot(prim.local_from_world[1].xyz, v),
              dot(prim.local_from_world[2].xyz, v));
}
vec3 rotate_to_world(SimPrimitive prim, vec3 v) {
  return v.x * prim.local_from_world[0].xyz + v.y * prim.local_from_world[1].xyz +
         v.z * prim.local_from_world[2].xyz;
}

// IEC 61966-2-1 transfer function: shading happens in linear light, the image is sRGB.
vec3 linear_to_srgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, greaterThan(c, vec3(0.0031308)));
}

// Whether a primitive's bounding sphere may meet the pyramid of rays through a tile: `tile` holds
// the normalised image coordinates (x0, x1, y0, y1) of its outermost pixel centres, `origin`
// and the push's rotation place the camera. Conservative: never false for a hit.
bool tile_may_hit(SimPrimitive prim, vec4 tile, vec3 origin) {
  if (prim.bounds.w < 0.0) return true;
  const vec3 d = prim.bounds.xyz - origin;
  // R^T d: the centre in the camera frame.
  const vec3 c = d.x * p.world_from_camera[0].xyz + d.y * p.world_from_camera[1].xyz +
                 d.z * p.world_from_camera[2].xyz;
  const float r = prim.bounds.w;
  if (c.z < -r) return false;
  // Inward normals of the four side planes (each through the camera centre).
  const vec3 planes[4] = vec3[4](vec3(1.0, 0.0, -tile.x), vec3(-1.0, 0.0, tile.y),
                                 vec3(0.0, 1.0, -tile.z), vec3(0.0, -1.0, tile.w));
  for (int k = 0; k < 4; ++k) {
    if (dot(planes[k], c) < -r * length(planes[k])) return false;
  }
  return true;
}

// What the intersection test reads of primitive k.
SimPrimitive primitive_geometry(uint k) {
  SimPrimitive prim;
  prim.local_from_world = prims[k].local_from_world;
  prim.size = prims[k].size;
  prim.kind = prims[k].kind;
  return prim;
}

// primitive_geometry(k) where k is the same in every active lane of the subgroup (the culled
// loop: the bit set is the workgroup's): one lane loads it and the others take it by
// broadcast. On lavapipe each load costs every lane that runs it tens of cycles, and these 17
// words per primitive per pixel were most of the render's time.
SimPrimitive shared_primitive_geometry(uint k) {
  SimPrimitive prim;
  if (subgroupElect()) prim = primitive_geometry(k);
  for (int r = 0; r < 3; ++r) prim.local_from_world[r] = subgroupBroadcastFirst(prim.local_from_world[r]);
  prim.size = subgroupBroadcastFirst(prim.size);
  prim.kind = subgroupBroadcastFirst(prim.kind);
  return prim;
}

// Keeps primitive k (its geometry in prim) when the ray o + s u enters it nearer than the best
// so far.
void consider(uint k, SimPrimitive prim, vec3 o, vec3 u, inout float best, inout uint hit, inout vec3 n_local) {
  vec3 n;
  const float s = sim_intersect(prim, to_local(prim, o), rotate_to_local(prim, u), n);
  if (s < best) {
    best = s;
    hit = k;
    n_local = n;
  }
}

void main() {
  const uvec2 pixel = gl_GlobalInvocationID.xy;
  const vec3 origin =
      vec3(p.world_from_camera[0].w, p.world_from_camera[1].w, p.world_from_camera[2].w);
  const bool cull = p.primitive_count <= SLAMM_SIM_CULL_CAPACITY;
  if (cull) {
    const uint lane = gl_LocalInvocationIndex, lanes = kLocalX * kLocalY * kLocalZ;
    const uint words = (p.primitive_count + 31u) / 32u;
    for (uint w = lane; w < words; w += lanes) s_visible[w] = 0u;
    barrier();
    const vec2 first = vec2(gl_WorkGroupID.xy * uvec2(kLocalX, kLocalY));
    const vec2 last = first + vec2(float(kLocalX - 1u), float(kLocalY - 1u));
    const vec2 lo = (first - p.intrinsics.zw) / p.intrinsics.xy;
    const vec2 hi = (last - p.intrinsics.zw) / p.intrinsics.xy;
    const vec4 tile = vec4(lo.x, hi.x, lo.y, hi.y);
    for (uint k = lane; k < p.primitive_count; k += lanes) {
      if (tile_may_hit(prims[k], tile, origin)) atomicOr(s_visible[k >> 5u], 1u << (k & 31u));
    }
    barrier();
  }
  if (pixel.x >= p.image_size.x || pixel.y >= p.image_size.y) return;
  const uint i = pixel.y * p.image_size.x + pixel.x;

  // The pixel's ray in the camera frame has z = 1, so its parameter along ray_c is camera z.
  const vec3 ray_c = vec3((float(pixel.x) - p.intrinsics.z) / p.intrinsics.x,
                          (float(pixel.y) - p.intrinsics.w) / p.intrinsics.y, 1.0);
  const vec3 dir = vec3(dot(p.world_from_camera[0].xyz, ray_c),
                        dot(p.world_from_camera[1].xyz, ray_c),
                        dot(p.world_from_camera[2].xyz, ray_c));
  const float ray_length = length(dir);  // metres of travel per metre of camera z
  const vec3 u = dir / ray_length;

  float best = kSimNoHit;
  uint hit = 0xffffffffu;
  vec3 n_local = vec3(0.0);
  const uint words = cull ? (p.primitive_count + 31u) / 32u : 0u;
  for (uint w = 0u; w < words; ++w) {
    uint bits = s_visible[w];
    while (bits != 0u) {
      const uint k = 32u * w + uint(findLSB(bits));
      bits &= bits - 1u;
      consider(k, shared_primitive_geometry(k), origin, u, best, hit, n_local);
    }
  }
  for (uint k = 0u; !cull && k < p.primitive_count; ++k) {
    consider(k, primitive_geometry(k), origin, u, best, hit, n_local);
  }
  if (hit == 0xffffffffu) {
    depth[i] = 0.0;
    rgba[i] = 0xff000000u;  // opaque black
    mask[i] = 0u;
    incidence[i] = 0.0;
    return;
  }
  const SimPrimitive prim = prims[hit];
  const vec3 point = origin + best * u;
  const vec3 n = normalize(rotate_to_world(prim, n_local));
  const float cos_view = abs(dot(n, u));

  vec3 albedo = sim_albedo(prim, to_local(prim, point), p.texture_seed);
  uint id = prim.id;
  if ((prim.flags & SLAMM_SIM_DECAL_TARGET) != 0u && n_local.z > 0.5) {
    // Later decals lie on top of earlier ones.
    for (uint k = 0u; k < p.decal_count; ++k) {
      const SimPrimitive decal = prims[p.primitive_count + k];
      const vec3 q = to_local(decal, point);
      if (abs(q.x) <= decal.size.x && abs(q.y) <= decal.size.y) {
        albedo = sim_albedo(decal, q, p.texture_seed);
        id = decal.id;
      }
    }
  }
  vec3 light = p.ambient.rgb;
  for (uint k = 0u; k < p.light_count; ++k) {
    const vec3 l = normalize(lights[k].position.xyz - lights[k].position.w * point);
    light += lights[k].colour.rgb * max(dot(n, l), 0.0);
  }

  depth[i] = best / ray_length;
  rgba[i] = packUnorm4x8(vec4(linear_to_srgb(albedo * light), 1.0));
  mask[i] = id;
  incidence[i] = cos_view;
}
