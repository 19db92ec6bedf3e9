// Index helpers shared by the compute shaders.
#ifndef SLAMM_INDEX_GLSL
#define SLAMM_INDEX_GLSL

#include "slamm_workgroup.glsl"

// Linear invocation index of a 1-D kernel dispatched with engine::groups_for_count(), whose
// grid spills into y beyond 65535 workgroups.
uint slamm_linear_index() {
  return gl_GlobalInvocationID.y * (gl_NumWorkGroups.x * kLocalX) + gl_GlobalInvocationID.x;
}

#endif
