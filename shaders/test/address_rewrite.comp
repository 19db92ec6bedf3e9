#version 460
// Engine self-test for buffers beyond maxStorageBufferRange: words[i] = words[i] * 3 + 1,
// reached through a buffer device address instead of a descriptor.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require
#include "engine_test_push.h"
#include "slamm_index.glsl"

#include "slamm_workgroup.glsl"
layout(buffer_reference, std430, buffer_reference_align = 4) buffer Words { uint w[]; };
layout(push_constant) uniform PushBlock { AddressPush p; };

void main() {
  const uint i = slamm_linear_index();
  if (i >= p.count) return;
  Words words = Words(p.address);
  words.w[i] = words.w[i] * 3u + 1u;
}
