#version 460
// Edge-preserving bilateral filter of metric depth (for tracking only; fusion uses raw depth).
// Weight of neighbour q for centre c: exp(-|q-c|^2 / 2 sigma_s^2 - (d_q-d_c)^2 / 2 sigma_r^2),
// over the (2r+1)^2 window; invalid neighbours are skipped and an invalid centre stays 0.
// Each invocation filters a run of SLAMM_BILATERAL_RUN pixels along x and reads each depth of
// the runs' joint window once: (2r+1)(2r+RUN) loads for RUN pixels, 17.5 a pixel for r = 3
// rather than 49. On lavapipe a load costs a lane tens of cycles, and so does a weight (an exp).
// The half window r is a specialization constant, and so is the choice between two ways of
// walking the window, which give the same sums (each pixel adds its taps in the same order):
//  - dense frames (the scene's): the window's loops unrolled, its rows in registers, each pixel
//    weighing only its own (2r+1)^2 taps. Looping at run time, each depth loaded was weighed
//    against every pixel of the run (70 weights a pixel for r = 3 instead of 49), and the
//    filter took twice as long (slamm bench bilateral at 640x480: 9.1 against 4.5 ms).
//  - sparse frames (an object's, its mask's pixels alone valid): loops, which a register whose
//    runs have no valid centre skips. lavapipe runs straight code in every lane of a register
//    whatever the lanes need, so unrolled, the objects' preprocessing took half as long again.
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_control_flow_attributes : require
#include "preprocess_common.glsl"

layout(binding = 0, r32f) uniform readonly imageBuffer src_texels;
float src(uint i) { return imageLoad(src_texels, int(i)).x; }
layout(std430, binding = 1) writeonly buffer Out { float dst[]; };

const int kRun = int(SLAMM_BILATERAL_RUN);
layout(constant_id = 3) const int kRadius = 3;      // PreprocessParams::radius
layout(constant_id = 4) const bool kSparse = false;  // PreprocessParams::sparse
const int kRow = 2 * kRadius + kRun;                 // depths of one row under the run's windows

float centre[kRun], sum[kRun], weight[kRun];
float inv_s, inv_r;

// Neighbour depth d at offset dp from the run's pixel j.
void add_tap(int j, float d, vec2 dp) {
  const float dd = d - centre[j];
  const float w = exp(-dot(dp, dp) * inv_s - dd * dd * inv_r);
  if (d > 0.0 && centre[j] > 0.0) {
    sum[j] += w * d;
    weight[j] += w;
  }
}

void window_unrolled(ivec2 first, ivec2 size) {
  [[unroll]] for (int dy = -kRadius; dy <= kRadius; ++dy) {
    const int y = first.y + dy;
    float row[kRow];  // 0 outside the image: skipped like an invalid depth
    [[unroll]] for (int k = 0; k < kRow; ++k) {
      const int x = first.x - kRadius + k;
      const bool inside = y >= 0 && y < size.y && x >= 0 && x < size.x;
      const float d = src(inside ? uint(y) * p.size.x + uint(x) : 0u);
      row[k] = inside ? d : 0.0;
    }
    [[unroll]] for (int j = 0; j < kRun; ++j) {
      [[unroll]] for (int dx = -kRadius; dx <= kRadius; ++dx) add_tap(j, row[j + kRadius + dx], vec2(dx, dy));
    }
  }
}

void window_loops(ivec2 first, ivec2 size, int run) {
  const int y_lo = max(first.y - kRadius, 0), y_hi = min(first.y + kRadius, size.y - 1);
  const int x_lo = max(first.x - kRadius, 0), x_hi = min(first.x + run - 1 + kRadius, size.x - 1);
  for (int y = y_lo; y <= y_hi; ++y) {
    for (int x = x_lo; x <= x_hi; ++x) {
      const float d = src(uint(y) * p.size.x + uint(x));
      if (d <= 0.0) continue;
      for (int j = 0; j < kRun; ++j) {
        const vec2 dp = vec2(x - (first.x + j), y - first.y);
        if (abs(dp.x) <= float(kRadius)) add_tap(j, d, dp);  // none past the run's end (centre 0)
      }
    }
  }
}

void main() {
  const ivec2 size = ivec2(p.size);
  const ivec2 first = ivec2(gl_GlobalInvocationID.x * SLAMM_BILATERAL_RUN, gl_GlobalInvocationID.y);
  if (first.x >= size.x || first.y >= size.y) return;
  const uint row_start = uint(first.y) * p.size.x;
  const int run = min(kRun, size.x - first.x);  // pixels of this run inside the image
  bool any_valid = false;
  for (int j = 0; j < kRun; ++j) {
    centre[j] = j < run ? src(row_start + uint(first.x + j)) : 0.0;
    sum[j] = 0.0;
    weight[j] = 0.0;
    any_valid = any_valid || centre[j] > 0.0;
  }
  inv_s = 0.5 / (p.sigma_space * p.sigma_space);
  inv_r = 0.5 / (p.sigma_range * p.sigma_range);
  if (!kSparse) {
    window_unrolled(first, size);
  } else if (any_valid) {
    window_loops(first, size, run);
  }
  for (int j = 0; j < run; ++j) {
    // weight >= 1 where the centre is valid: it contributes exp(0) to itself.
    dst[row_start + uint(first.x + j)] = centre[j] > 0.0 ? sum[j] / weight[j] : 0.0;
  }
}
