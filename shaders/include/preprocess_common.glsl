// Declarations shared by the preprocess shaders: workgroup size, push constants, pixel guard.
#ifndef SLAMM_PREPROCESS_COMMON_GLSL
#define SLAMM_PREPROCESS_COMMON_GLSL

#include "preprocess_push.h"

#include "slamm_workgroup.glsl"

layout(push_constant) uniform PushBlock {
  PreprocessPush p;
};

// The pixel of this invocation, or false when it lies outside the output (partial groups).
bool slamm_pixel(out ivec2 pixel, out uint index) {
  pixel = ivec2(gl_GlobalInvocationID.xy);
  index = uint(pixel.y) * p.size.x + uint(pixel.x);
  return pixel.x < int(p.size.x) && pixel.y < int(p.size.y);
}

#endif
