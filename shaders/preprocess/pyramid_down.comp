#version 460
// One pyramid level down by 2x2 blocks. Depth: the mean of the valid children within
// depth_jump of the nearest valid child, so that depth edges are not blurred into phantom
// surfaces; no valid child -> 0. Intensity: the plain mean of the four children.
#extension GL_GOOGLE_include_directive : require
#include "preprocess_common.glsl"

layout(binding = 0, r32f) uniform readonly imageBuffer fine_depth;
layout(binding = 1, r32f) uniform readonly imageBuffer fine_intensity;
layout(std430, binding = 2) writeonly buffer CoarseDepth { float coarse_depth[]; };
layout(std430, binding = 3) writeonly buffer CoarseIntensity { float coarse_intensity[]; };

void main() {
  ivec2 pixel;
  uint i;
  if (!slamm_pixel(pixel, i)) return;
  const uint w = p.input_size.x;
  const uint base = uint(2 * pixel.y) * w + uint(2 * pixel.x);
  const uint child[4] = uint[4](base, base + 1u, base + w, base + w + 1u);

  float nearest = 0.0;
  float intensity = 0.0;
  for (int k = 0; k < 4; ++k) {
    const float d = imageLoad(fine_depth, int(child[k])).x;
    if (d > 0.0 && (nearest == 0.0 || d < nearest)) nearest = d;
    intensity += imageLoad(fine_intensity, int(child[k])).x;
  }
  float sum = 0.0;
  float count = 0.0;
  for (int k = 0; k < 4; ++k) {
    const float d = imageLoad(fine_depth, int(child[k])).x;
    if (d > 0.0 && d - nearest <= p.depth_jump) {
      sum += d;
      count += 1.0;
    }
  }
  coarse_depth[i] = count > 0.0 ? sum / count : 0.0;
  coarse_intensity[i] = 0.25 * intensity;
}
