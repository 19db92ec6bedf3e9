#version 460
// H: the foreground mask of a level set, 1 where phi <= 0 and 0 elsewhere (a NaN is background).
// One uint per pixel, the mask layout TSDF fusion reads (non-zero = the pixel may contribute).
#extension GL_GOOGLE_include_directive : require
#include "levelset_common.glsl"

layout(binding = 0, r32f) uniform readonly imageBuffer phi;  // a texel buffer (engine/texel_view.h)
layout(std430, binding = 1) writeonly buffer Mask { uint mask[]; };

void main() {
  ivec2 pixel;
  uint i;
  if (!levelset_pixel(pixel, i)) return;
  mask[i] = imageLoad(phi, int(i)).x <= 0.0 ? 1u : 0u;
}
