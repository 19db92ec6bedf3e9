#version 460
// Edge-preserving bilateral filter of metric depth (for tracking only; fusion uses raw depth).
// Weight of neighbour q for centre c: exp(-|q-c|^2 / 2 sigma_s^2 - (d_q-d_c)^2 / 2 sigma_r^2),
// over the (2r+1)^2 window; invalid neighbours are skipped and an invalid centre stays 0.
// Each invocation filters a run of SLAMM_BILATERAL_RUN pixels along x and reads each depth of
// the runs' joint window once: (2r+1)(2r+RUN) loads for RUN pixels, 17.5 a pixel for r = 3
// rather than 49. On lavapipe a load costs a lane tens of cycles and the weights a few, so the
// loads are the filter's cost. Each pixel still sums its own taps in the same order.
#extension GL_GOOGLE_include_directive : require
#include "preprocess_common.glsl"

layout(binding = 0, r32f) uniform readonly imageBuffer src_texels;
float src(uint i) { return imageLoad(src_texels, int(i)).x; }
layout(std430, binding = 1) writeonly buffer Out { float dst[]; };

const int kRun = int(SLAMM_BILATERAL_RUN);

void main() {
  const ivec2 size = ivec2(p.size);
  const ivec2 first = ivec2(gl_GlobalInvocationID.x * SLAMM_BILATERAL_RUN, gl_GlobalInvocationID.y);
  if (first.x >= size.x || first.y >= size.y) return;
  const uint row = uint(first.y) * p.size.x;
  const int run = min(kRun, size.x - first.x);  // pixels of this run inside the image
  float centre[kRun], sum[kRun], weight[kRun];
  for (int j = 0; j < kRun; ++j) {
    centre[j] = j < run ? src(row + uint(first.x + j)) : 0.0;
    sum[j] = 0.0;
    weight[j] = 0.0;
  }
  // A run without a valid centre writes zeros and leaves: a register whose lanes have all left
  // skips the window's loops (an object's frames are mostly invalid outside its mask).
  bool any_valid = false;
  for (int j = 0; j < kRun; ++j) any_valid = any_valid || centre[j] > 0.0;
  if (!any_valid) {
    for (int j = 0; j < run; ++j) dst[row + uint(first.x + j)] = 0.0;
    return;
  }
  const float inv_s = 0.5 / (p.sigma_space * p.sigma_space);
  const float inv_r = 0.5 / (p.sigma_range * p.sigma_range);
  const int y_lo = max(first.y - p.radius, 0), y_hi = min(first.y + p.radius, size.y - 1);
  const int x_lo = max(first.x - p.radius, 0), x_hi = min(first.x + run - 1 + p.radius, size.x - 1);
  for (int y = y_lo; y <= y_hi; ++y) {
    for (int x = x_lo; x <= x_hi; ++x) {
      const float d = src(uint(y) * p.size.x + uint(x));
      if (d <= 0.0) continue;
      for (int j = 0; j < kRun; ++j) {
        const vec2 dp = vec2(x - (first.x + j), y - first.y);
        if (centre[j] <= 0.0 || abs(dp.x) > float(p.radius)) continue;  // 0 past the run's end too
        const float dd = d - centre[j];
        const float w = exp(-dot(dp, dp) * inv_s - dd * dd * inv_r);
        sum[j] += w * d;
        weight[j] += w;
      }
    }
  }
  for (int j = 0; j < run; ++j) {
    // weight >= 1 where the centre is valid: it contributes exp(0) to itself.
    dst[row + uint(first.x + j)] = centre[j] > 0.0 ? sum[j] / weight[j] : 0.0;
  }
}
