#version 460
// The reference intensity E's photometric term samples, with what is not a surface marked:
// -1 where the reference vertex is invalid (w = 0), the intensity (in [0, 1]) elsewhere.
// icp_reduce.comp's photometric sample reads twelve reference pixels, and with this each is one
// load ("a surface, and its intensity") instead of two; on lavapipe every load costs each lane
// tens of cycles and loads are most of the reduction's time. Run once per pyramid level of a
// track, before its iterations.
#extension GL_GOOGLE_include_directive : require
#include "slamm_index.glsl"
#include "icp_push.h"

layout(push_constant) uniform PushBlock { IcpPush p; };
// Inputs are texel buffers (engine/texel_view.h says why).
layout(binding = 0, rgba32f) uniform readonly imageBuffer ref_vertex;
layout(binding = 1, r32f) uniform readonly imageBuffer ref_intensity;
layout(std430, binding = 2) writeonly buffer Marked { float marked[]; };

void main() {
  const uint i = slamm_linear_index();
  if (i >= p.size.x * p.size.y) return;
  marked[i] = imageLoad(ref_vertex, int(i)).w > 0.0 ? imageLoad(ref_intensity, int(i)).x : -1.0;
}
