#version 460
// Engine self-test for storage images: dst = 2 * src, texel by texel (R32F).
#extension GL_GOOGLE_include_directive : require
#include "slamm_workgroup.glsl"
layout(binding = 0, r32f) uniform readonly image2D src;
layout(binding = 1, r32f) uniform writeonly image2D dst;

void main() {
  const ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(p, imageSize(src)))) return;
  imageStore(dst, p, 2.0 * imageLoad(src, p));
}
