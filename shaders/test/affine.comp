#version 460
// Engine self-test: out[i] = scale * in[i] + offset, with scale a push constant, offset a
// specialization constant and the workgroup size specialised by the host.
#extension GL_GOOGLE_include_directive : require
#include "engine_test_push.h"
#include "slamm_index.glsl"

#include "slamm_workgroup.glsl"
layout(constant_id = 3) const float kOffset = 0.0;
layout(push_constant) uniform PushBlock { AffinePush p; };
layout(std430, binding = 0) readonly buffer In { float src[]; };
layout(std430, binding = 1) writeonly buffer Out { float dst[]; };

void main() {
  const uint i = slamm_linear_index();
  if (i >= p.count) return;
  dst[i] = p.scale * src[i] + kOffset;
}
