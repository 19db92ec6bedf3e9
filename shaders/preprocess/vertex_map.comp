#version 460
// Vertex map: V(u,v) = d * K^-1 (u, v, 1) in the camera frame; w = 1 marks a valid vertex,
// an invalid depth gives (0,0,0,0).
#extension GL_GOOGLE_include_directive : require
#include "preprocess_common.glsl"

layout(binding = 0, r32f) uniform readonly imageBuffer depth;
layout(std430, binding = 1) writeonly buffer Vertex { vec4 vertex[]; };

void main() {
  ivec2 pixel;
  uint i;
  if (!slamm_pixel(pixel, i)) return;
  vertex[i] = slamm_vertex(pixel, imageLoad(depth, int(i)).x);
}
