// Trilinear sampling of a TSDF volume (brick-major voxels, see tsdf_voxel.glsl). Positions are
// in voxel units of the volume frame: voxel (i, j, k) has its centre at (i + .5, j + .5, k + .5).
// host/slam/tsdf_reference.cpp mirrors these functions.
#ifndef SLAMM_TSDF_SAMPLE_GLSL
#define SLAMM_TSDF_SAMPLE_GLSL

#include "tsdf_voxel.glsl"

// Nearest voxel's tsdf (1 outside the volume or where unobserved): for the big marching steps.
float tsdf_nearest(Voxels volume, vec3 pos, uint n) {
  const ivec3 c = ivec3(floor(pos));
  if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, ivec3(n)))) return 1.0;
  return voxel_tsdf(volume.v[voxel_index(c, n)]).x;
}

// Trilinear tsdf over the observed voxels among the eight around pos (their weights
// renormalised), and whether that is trustworthy: observed voxels must carry at least a
// quarter of the interpolation weight. Unobserved space - behind the truncation band, or where
// a depth pixel dropped out - must neither fake a surface nor punch a hole next to one.
vec2 tsdf_trilinear(Voxels volume, vec3 pos, uint n) {
  const vec3 q = pos - 0.5;
  const ivec3 base = ivec3(floor(q));
  const vec3 f = q - vec3(base);
  float value = 0.0, total = 0.0;
  for (int i = 0; i < 8; ++i) {
    const ivec3 o = ivec3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    const ivec3 c = base + o;
    if (any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, ivec3(n)))) continue;
    const vec2 fw = voxel_tsdf(volume.v[voxel_index(c, n)]);
    if (fw.y <= 0.0) continue;
    const vec3 w = mix(1.0 - f, f, vec3(o));
    value += w.x * w.y * w.z * fw.x;
    total += w.x * w.y * w.z;
  }
  return total >= 0.25 ? vec2(value / total, 1.0) : vec2(1.0, 0.0);
}

// Trilinear colour of the observed voxels around pos (weighted by colour weight > 0).
vec3 colour_trilinear(Voxels volume, vec3 pos, uint n) {
  const vec3 q = pos - 0.5;
  const ivec3 base = ivec3(floor(q));
  const vec3 f = q - vec3(base);
  vec3 sum = vec3(0.0);
  float total = 0.0;
  for (int i = 0; i < 8; ++i) {
    const ivec3 o = ivec3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    const ivec3 c = clamp(base + o, ivec3(0), ivec3(n - 1));
    const vec4 rgbw = unpackUnorm4x8(volume.v[voxel_index(c, n)].y);
    if (rgbw.w <= 0.0) continue;
    const vec3 w = mix(1.0 - f, f, vec3(o));
    const float weight = w.x * w.y * w.z;
    sum += weight * rgbw.rgb;
    total += weight;
  }
  return total > 0.0 ? sum / total : vec3(0.0);
}

#endif
