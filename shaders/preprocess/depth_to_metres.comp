#version 460
// Raw 16-bit depth (two pixels per 32-bit word, little-endian) -> metres; 0, nearer than
// min_depth or farther than max_depth -> 0 (invalid). DESIGN.md section 5, Preprocess.
#extension GL_GOOGLE_include_directive : require
#include "preprocess_common.glsl"

layout(binding = 0, r32ui) uniform readonly uimageBuffer raw;
layout(std430, binding = 1) writeonly buffer Depth { float depth[]; };

void main() {
  ivec2 pixel;
  uint i;
  if (!slamm_pixel(pixel, i)) return;
  const uint value = (imageLoad(raw, int(i >> 1)).x >> ((i & 1u) * 16u)) & 0xffffu;
  const float d = float(value) * p.depth_scale;
  depth[i] = (value == 0u || d < p.min_depth || d > p.max_depth) ? 0.0 : d;
}
