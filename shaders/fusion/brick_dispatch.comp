#version 460
// One invocation: turns the culled brick count (list[0]) into vkCmdDispatchIndirect arguments
// (list[1..3]), spilling into y beyond 65535 workgroups, at least one group (which exits).
#extension GL_GOOGLE_include_directive : require
#include "slamm_workgroup.glsl"

layout(std430, binding = 0) buffer List { uint list[]; };

void main() {
  const uint count = list[0];
  const uint x = clamp(count, 1u, 65535u);
  list[1] = x;
  list[2] = max((count + x - 1u) / x, 1u);
  list[3] = 1u;
}
