#version 460
// Kinect-like depth noise on the simulated camera's ideal depth (robot/sim/scene.h DepthNoise),
// each effect switchable. Per pixel, in this order:
//   1. edge dropout: within edge_width px (Chebyshev) of a neighbour more than edge_jump away
//      (or missing), the pixel reads 0 with edge_probability ("flying pixels", shadows);
//   2. grazing dropout: with the angle a between the normal and the view ray, the pixel reads 0
//      with probability clamp((a - start) / (end - start), 0, 1);
//   3. axial noise: z += sigma(z) g, g ~ N(0, 1), sigma(z) = sigma_min + sigma_z2 (z - z_min)^2;
//   4. quantisation in disparity: z = 1 / (k round(1 / (k z))), steps of k z^2 (Kinect v1);
//   5. the sensor's range: outside [min_depth, max_depth] reads 0.
// Every random number is a hash of (pixel, frame index, scene seed, draw) - sim_hash.glsl - so
// a frame replays exactly. One invocation covers two consecutive pixels, so that it also writes
// their packed 16-bit millimetres (the data sets' and the preprocessor's raw depth layout: two
// pixels per word, the first in the low half) without atomics.
#extension GL_GOOGLE_include_directive : require
#include "slamm_index.glsl"
#include "sim_hash.glsl"
#include "sim_render.h"

layout(push_constant) uniform PushBlock { SimNoisePush p; };
// Inputs are texel buffers (engine/texel_view.h says why).
layout(binding = 0, r32f) uniform readonly imageBuffer ideal_texels;
layout(binding = 1, r32f) uniform readonly imageBuffer incidence;
float ideal(uint i) { return imageLoad(ideal_texels, int(i)).x; }
layout(std430, binding = 2) writeonly buffer Metres { float metres[]; };
layout(std430, binding = 3) writeonly buffer Millimetres { uint millimetres[]; };

// The pixel's random stream: one full hash of (pixel, frame, seed), then one round per draw.
uint stream_start(uint pixel) {
  return sim_hash4(pixel, p.frame_index, p.seed.x ^ sim_hash(p.seed.y), 0u);
}
float draw(uint start, uint which) { return sim_unit(which == 0u ? start : sim_hash(start ^ which)); }
const uint kDrawEdge = 0u, kDrawGrazing = 1u, kDrawGauss1 = 2u, kDrawGauss2 = 3u;

bool near_edge(uint i, float z) {
  const int w = int(p.image_size.x), h = int(p.image_size.y);
  const int x = int(i % p.image_size.x), y = int(i / p.image_size.x);
  for (int dy = -p.edge_width; dy <= p.edge_width; ++dy) {
    for (int dx = -p.edge_width; dx <= p.edge_width; ++dx) {
      const int nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const float zn = ideal(uint(ny * w + nx));
      if (zn <= 0.0 || abs(zn - z) > p.edge_jump) return true;
    }
  }
  return false;
}

float sensed(uint i) {
  float z = ideal(i);
  if (z <= 0.0) return 0.0;
  const uint stream = stream_start(i);
  if ((p.effects & SLAMM_SIM_NOISE_EDGES) != 0u && near_edge(i, z) &&
      draw(stream, kDrawEdge) < p.edge_probability) {
    return 0.0;
  }
  // Most surfaces face the camera well inside the ramp's start: no acos for them.
  const float c = clamp(imageLoad(incidence, int(i)).x, 0.0, 1.0);
  if ((p.effects & SLAMM_SIM_NOISE_GRAZING) != 0u && c < cos(radians(p.grazing_start_deg))) {
    const float angle = degrees(acos(c));
    const float span = max(p.grazing_end_deg - p.grazing_start_deg, 1e-6);
    const float drop = clamp((angle - p.grazing_start_deg) / span, 0.0, 1.0);
    if (draw(stream, kDrawGrazing) < drop) return 0.0;
  }
  if ((p.effects & SLAMM_SIM_NOISE_AXIAL) != 0u) {
    // Box-Muller; u1 in (0, 1] keeps the logarithm finite.
    const float u1 = 1.0 - draw(stream, kDrawGauss1), u2 = draw(stream, kDrawGauss2);
    const float g = sqrt(-2.0 * log(u1)) * cos(6.28318530718 * u2);
    const float dz = z - p.z_min;
    z += (p.sigma_min + p.sigma_z2 * dz * dz) * g;
  }
  if ((p.effects & SLAMM_SIM_NOISE_QUANTIZATION) != 0u && p.step_at_1m > 0.0 && z > 0.0) {
    const float level = round(1.0 / (p.step_at_1m * z));
    z = level > 0.0 ? 1.0 / (p.step_at_1m * level) : 0.0;
  }
  return (z < p.min_depth || z > p.max_depth) ? 0.0 : z;
}

void main() {
  const uint pair = slamm_linear_index();
  const uint count = p.image_size.x * p.image_size.y;
  if (2u * pair >= count) return;
  uint packed = 0u;
  for (uint k = 0u; k < 2u; ++k) {
    const uint i = 2u * pair + k;
    if (i >= count) break;
    const float z = sensed(i);
    metres[i] = z;
    packed |= uint(clamp(round(z * 1000.0), 0.0, 65535.0)) << (16u * k);
  }
  millimetres[pair] = packed;
}
