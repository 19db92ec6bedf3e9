#version 460
// Normal map from the cross product of central differences of the vertex map,
// n = normalize((V(u+1,v) - V(u-1,v)) x (V(u,v+1) - V(u,v-1))), turned to face the camera.
// Invalid (0,0,0,0) at the border, next to an invalid vertex, or across a depth jump larger
// than normal_jump_ratio * depth; w = 1 marks a valid normal.
// It reads the five depths and rebuilds their vertices with vertex_map.comp's slamm_vertex
// (preprocess_common.glsl) rather than reading five vertices: on lavapipe a load costs
// each lane tens of cycles, and a vec4 is four of them, so this pass took 8x the vertex map's
// time; rebuilding is a few multiplies.
#extension GL_GOOGLE_include_directive : require
#include "preprocess_common.glsl"

layout(binding = 0, r32f) uniform readonly imageBuffer depth_texels;
float depth(uint i) { return imageLoad(depth_texels, int(i)).x; }
layout(std430, binding = 1) writeonly buffer Normal { vec4 normal[]; };

void main() {
  ivec2 pixel;
  uint i;
  if (!slamm_pixel(pixel, i)) return;
  const uint w = p.size.x;
  if (pixel.x == 0 || pixel.y == 0 || pixel.x + 1 >= int(p.size.x) ||
      pixel.y + 1 >= int(p.size.y)) {
    normal[i] = vec4(0.0);
    return;
  }
  const vec4 c = slamm_vertex(pixel, depth(i));
  const vec4 l = slamm_vertex(pixel + ivec2(-1, 0), depth(i - 1u));
  const vec4 r = slamm_vertex(pixel + ivec2(1, 0), depth(i + 1u));
  const vec4 u = slamm_vertex(pixel + ivec2(0, -1), depth(i - w));
  const vec4 d = slamm_vertex(pixel + ivec2(0, 1), depth(i + w));
  const float limit = p.normal_jump_ratio * c.z;
  const bool valid = c.w > 0.0 && l.w > 0.0 && r.w > 0.0 && u.w > 0.0 && d.w > 0.0 &&
                     abs(l.z - c.z) <= limit && abs(r.z - c.z) <= limit &&
                     abs(u.z - c.z) <= limit && abs(d.z - c.z) <= limit;
  const vec3 n = cross(r.xyz - l.xyz, d.xyz - u.xyz);
  const float len = length(n);
  if (!valid || len <= 0.0) {
    normal[i] = vec4(0.0);
    return;
  }
  const vec3 unit = n / len;
  normal[i] = vec4(dot(unit, c.xyz) > 0.0 ? -unit : unit, 1.0);
}
