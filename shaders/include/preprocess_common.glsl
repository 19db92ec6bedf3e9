// Declarations shared by the preprocess shaders: workgroup size, push constants, pixel guard.
// The shaders read their input maps as texel buffers (engine/texel_view.h says why).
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

// The camera-frame vertex d K^-1 (x, y, 1) of pixel (x, y) at depth d, w = 1; (0, 0, 0, 0) where d
// is invalid. vertex_map.comp writes it, normal_map.comp rebuilds it from depth: one expression,
// so both get the same floats.
vec4 slamm_vertex(ivec2 pixel, float d) {
  if (d <= 0.0) return vec4(0.0);
  const vec4 k = p.intrinsics;
  return vec4((float(pixel.x) - k.z) / k.x * d, (float(pixel.y) - k.w) / k.y * d, d, 1.0);
}

#endif
