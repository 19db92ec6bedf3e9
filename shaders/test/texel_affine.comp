#version 460
// Engine self-test for texel views: out[i] = scale * in[i] + offset, as test/affine.comp, with
// `in` read through a storage texel buffer (engine::TexelView) instead of a storage buffer.
#extension GL_GOOGLE_include_directive : require
#include "engine_test_push.h"
#include "slamm_index.glsl"

#include "slamm_workgroup.glsl"
layout(constant_id = 3) const float kOffset = 0.0;
layout(push_constant) uniform PushBlock { AffinePush p; };
layout(binding = 0, r32f) uniform readonly imageBuffer src;
layout(std430, binding = 1) writeonly buffer Out { float dst[]; };

void main() {
  const uint i = slamm_linear_index();
  if (i >= p.count) return;
  dst[i] = p.scale * imageLoad(src, int(i)).x + kOffset;
}
