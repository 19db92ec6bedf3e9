// Declarations shared by the level-set shaders: workgroup size, push constants, and the pixel of
// an invocation inside the dispatch window.
#ifndef SLAMM_LEVELSET_COMMON_GLSL
#define SLAMM_LEVELSET_COMMON_GLSL

#include "levelset_push.h"

#include "slamm_workgroup.glsl"

layout(push_constant) uniform PushBlock {
  LevelsetPush p;
};

// The image pixel of this invocation (window origin + invocation id), or false when the
// invocation lies past the window (partial workgroups).
bool levelset_pixel(out ivec2 pixel, out uint index) {
  const uvec2 local = gl_GlobalInvocationID.xy;
  pixel = ivec2(p.roi_origin + local);
  index = uint(pixel.y) * p.size.x + uint(pixel.x);
  return local.x < p.roi_size.x && local.y < p.roi_size.y;
}

#endif
