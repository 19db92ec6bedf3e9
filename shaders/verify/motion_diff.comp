#version 460
// Gamma, per pixel (paper eq. 7, I_o = I_v - I_l): the model's virtual image I_v = Upsilon(S_0,
// T_wl) against the live frame I_l. Depth decides where both are valid: a difference beyond
// max(min_depth_diff, noise_z2 z^2) is motion, with its sign (arrived / left). Where the depths
// agree, an intensity change beyond intensity_diff is motion too: an object pushed along its
// own footprint keeps the depth but not the colour. Pixels without both depths, or under the
// exclusion mask (the robot's own links, DESIGN.md section 5), are never motion.
#extension GL_GOOGLE_include_directive : require
#include "motion_push.h"
#include "slamm_workgroup.glsl"

layout(push_constant) uniform PushBlock { MotionPush p; };
// Inputs are texel buffers (engine/texel_view.h says why).
layout(binding = 0, r32f) uniform readonly imageBuffer virtual_depth;
layout(binding = 1, r32f) uniform readonly imageBuffer virtual_intensity;
layout(binding = 2, r32f) uniform readonly imageBuffer live_depth;
layout(binding = 3, r32f) uniform readonly imageBuffer live_intensity;
layout(binding = 4, r32ui) uniform readonly uimageBuffer exclude;
layout(std430, binding = 5) writeonly buffer Codes { uint codes[]; };

uint motion_code(uint i) {
  if ((p.flags & SLAMM_MOTION_EXCLUDE) != 0u && imageLoad(exclude, int(i)).x != 0u) return SLAMM_MOTION_NONE;
  const float dv = imageLoad(virtual_depth, int(i)).x;
  const float dl = imageLoad(live_depth, int(i)).x;
  if (!(dv > 0.0) || !(dl > 0.0)) return SLAMM_MOTION_NONE;
  const float threshold = max(p.min_depth_diff, p.noise_z2 * dl * dl);
  const float diff = dv - dl;
  if (diff > threshold) return SLAMM_MOTION_NEARER;
  if (-diff > threshold) return SLAMM_MOTION_FARTHER;
  if (p.intensity_diff > 0.0 && abs(imageLoad(virtual_intensity, int(i)).x - imageLoad(live_intensity, int(i)).x) > p.intensity_diff) {
    return SLAMM_MOTION_APPEARANCE;
  }
  return SLAMM_MOTION_NONE;
}

void main() {
  const uvec2 pixel = gl_GlobalInvocationID.xy;
  if (pixel.x >= p.size.x || pixel.y >= p.size.y) return;
  const uint i = pixel.y * p.size.x + pixel.x;
  codes[i] = motion_code(i);
}
