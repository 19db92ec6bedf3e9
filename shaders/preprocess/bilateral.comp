#version 460
// Edge-preserving bilateral filter of metric depth (for tracking only; fusion uses raw depth).
// Weight of neighbour q for centre c: exp(-|q-c|^2 / 2 sigma_s^2 - (d_q-d_c)^2 / 2 sigma_r^2),
// over the (2r+1)^2 window; invalid neighbours are skipped and an invalid centre stays 0.
#extension GL_GOOGLE_include_directive : require
#include "preprocess_common.glsl"

layout(std430, binding = 0) readonly buffer In { float src[]; };
layout(std430, binding = 1) writeonly buffer Out { float dst[]; };

void main() {
  ivec2 pixel;
  uint i;
  if (!slamm_pixel(pixel, i)) return;
  const float centre = src[i];
  if (centre <= 0.0) {
    dst[i] = 0.0;
    return;
  }
  const float inv_s = 0.5 / (p.sigma_space * p.sigma_space);
  const float inv_r = 0.5 / (p.sigma_range * p.sigma_range);
  const ivec2 size = ivec2(p.size);
  const ivec2 lo = max(pixel - p.radius, ivec2(0));
  const ivec2 hi = min(pixel + p.radius, size - 1);
  float sum = 0.0;
  float weight = 0.0;
  for (int y = lo.y; y <= hi.y; ++y) {
    for (int x = lo.x; x <= hi.x; ++x) {
      const float d = src[uint(y) * p.size.x + uint(x)];
      if (d <= 0.0) continue;
      const vec2 dp = vec2(x - pixel.x, y - pixel.y);
      const float dd = d - centre;
      const float w = exp(-dot(dp, dp) * inv_s - dd * dd * inv_r);
      sum += w * d;
      weight += w;
    }
  }
  dst[i] = sum / weight;  // weight >= 1: the centre itself contributes exp(0)
}
