// Procedural surface patterns of the simulated scene (robot/sim/scene.h ProceduralTexture),
// evaluated at a point in the primitive's (or decal's) frame, in metres, so patterns keep their
// physical size. host/sim/render_reference.cpp computes the same.
#ifndef SLAMM_SIM_TEXTURE_GLSL
#define SLAMM_SIM_TEXTURE_GLSL

#include "sim_hash.glsl"
#include "sim_render.h"

// A random value in [0, 1) per integer lattice point: the coordinates mixed by odd multipliers
// (Teschner et al.'s spatial hash primes), then one full-avalanche round - a quarter of the
// cost of sim_hash4, which matters with 16 lookups per textured pixel.
float sim_lattice(ivec3 c, uint seed) {
  const uint mixed = (uint(c.x) * 73856093u) ^ (uint(c.y) * 19349663u) ^ (uint(c.z) * 83492791u);
  return sim_unit(sim_hash(mixed ^ seed));
}

// Value noise: trilinear interpolation of lattice values with smoothstep weights (continuous,
// so GPU and CPU agree to rounding even where coordinates differ in the last bit).
float sim_value_noise(vec3 p, uint seed) {
  const vec3 f = floor(p);
  const ivec3 c = ivec3(f);
  const vec3 t = p - f;
  const vec3 w = t * t * (3.0 - 2.0 * t);
  float v[8];
  for (int k = 0; k < 8; ++k) {
    v[k] = sim_lattice(c + ivec3(k & 1, (k >> 1) & 1, (k >> 2) & 1), seed);
  }
  const float x00 = mix(v[0], v[1], w.x), x10 = mix(v[2], v[3], w.x);
  const float x01 = mix(v[4], v[5], w.x), x11 = mix(v[6], v[7], w.x);
  return mix(mix(x00, x10, w.y), mix(x01, x11, w.y), w.z);
}

// Linear RGB albedo of a primitive's surface at local point p.
vec3 sim_albedo(SimPrimitive prim, vec3 p, uint seed) {
  if (prim.texture == SLAMM_SIM_PLAIN) return prim.colour0.rgb;
  const float scale = prim.colour0.w;
  const float c = cos(prim.colour1.w), s = sin(prim.colour1.w);
  // The pattern turned by `angle` about local z: rotate the point the other way.
  const vec3 q = vec3(c * p.x + s * p.y, -s * p.x + c * p.y, p.z);
  float blend;
  if (prim.texture == SLAMM_SIM_CHECKER) {
    const ivec3 cell = ivec3(floor(q / scale));
    blend = float((cell.x + cell.y + cell.z) & 1);
  } else if (prim.texture == SLAMM_SIM_STRIPES) {
    blend = fract(q.x / scale) < 0.5 ? 0.0 : 1.0;
  } else {
    // Two octaves: blotches of the feature size with finer grain on top.
    blend = 0.65 * sim_value_noise(p / scale, seed) +
            0.35 * sim_value_noise(2.0 * p / scale, seed ^ 0x9e3779b9u);
  }
  return mix(prim.colour0.rgb, prim.colour1.rgb, blend);
}

#endif
