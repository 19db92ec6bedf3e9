#version 460
// Intensity I = 0.299 R + 0.587 G + 0.114 B in [0, 1] from RGBA8 (R in the low byte).
#extension GL_GOOGLE_include_directive : require
#include "preprocess_common.glsl"

layout(binding = 0, r32ui) uniform readonly uimageBuffer rgba;
layout(std430, binding = 1) writeonly buffer Intensity { float intensity[]; };

void main() {
  ivec2 pixel;
  uint i;
  if (!slamm_pixel(pixel, i)) return;
  const vec4 c = unpackUnorm4x8(imageLoad(rgba, int(i)).x);
  intensity[i] = 0.299 * c.r + 0.587 * c.g + 0.114 * c.b;
}
