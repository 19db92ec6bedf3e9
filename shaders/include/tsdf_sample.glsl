// Trilinear sampling of a TSDF volume (brick-major voxels, see tsdf_voxel.glsl). Positions are
// in voxel units of the volume frame: voxel (i, j, k) has its centre at (i + .5, j + .5, k + .5).
// host/slam/tsdf_reference.cpp mirrors these functions.
//
// The volume is read through two texel buffers (TsdfVolume::tsdf_words() and colour_words()),
// which the including shader binds at SLAMM_TSDF_TEXELS_BINDING and the binding after it
// (engine/texel_view.h says why texel buffers).
#ifndef SLAMM_TSDF_SAMPLE_GLSL
#define SLAMM_TSDF_SAMPLE_GLSL

#include "tsdf_voxel.glsl"

#ifndef SLAMM_TSDF_TEXELS_BINDING
#error "define SLAMM_TSDF_TEXELS_BINDING before including tsdf_sample.glsl"
#endif
layout(binding = SLAMM_TSDF_TEXELS_BINDING, r32ui) uniform readonly uimageBuffer tsdf_texels;
layout(binding = SLAMM_TSDF_TEXELS_BINDING + 1, r32ui) uniform readonly uimageBuffer colour_texels;

uint tsdf_word(uint index) { return imageLoad(tsdf_texels, int(index)).x; }
uvec2 voxel_words(uint index) { return uvec2(tsdf_word(index), imageLoad(colour_texels, int(index)).x); }

// Whether voxel c lies outside a volume of n^3.
bool outside_volume(ivec3 c, uint n) { return any(lessThan(c, ivec3(0))) || any(greaterThanEqual(c, ivec3(n))); }

// Nearest voxel's tsdf (1 outside the volume or where unobserved): for the big marching steps.
float tsdf_nearest(vec3 pos, uint n) {
  const ivec3 c = ivec3(floor(pos));
  if (outside_volume(c, n)) return 1.0;
  return voxel_tsdf(tsdf_word(voxel_index(c, n))).x;
}

// Trilinear tsdf over the observed voxels among the eight around pos (their weights
// renormalised), and whether that is trustworthy: observed voxels must carry at least a
// quarter of the interpolation weight. Unobserved space - behind the truncation band, or where
// a depth pixel dropped out - must neither fake a surface nor punch a hole next to one.
vec2 tsdf_trilinear(vec3 pos, uint n) {
  const vec3 q = pos - 0.5;
  const ivec3 base = ivec3(floor(q));
  const vec3 f = q - vec3(base);
  float value = 0.0, total = 0.0;
  for (int i = 0; i < 8; ++i) {
    const ivec3 o = ivec3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
    const ivec3 c = base + o;
    if (outside_volume(c, n)) continue;
    const vec2 fw = voxel_tsdf(tsdf_word(voxel_index(c, n)));
    if (fw.y <= 0.0) continue;
    const vec3 w = mix(1.0 - f, f, vec3(o));
    value += w.x * w.y * w.z * fw.x;
    total += w.x * w.y * w.z;
  }
  return total >= 0.25 ? vec2(value / total, 1.0) : vec2(1.0, 0.0);
}

// Voxel c, or all-zero (unobserved, no colour) outside the volume.
uvec2 voxel_or_empty(ivec3 c, uint n) {
  if (outside_volume(c, n)) return uvec2(0u);
  return voxel_words(voxel_index(c, n));
}

// (tsdf, 1) of an observed voxel's tsdf word, (0, 0) of an unobserved one: as tsdf_trilinear
// counts it.
vec2 counted(uint tsdf_word) {
  const vec2 fw = unpackHalf2x16(tsdf_word);
  return fw.y > 0.0 ? vec2(fw.x, 1.0) : vec2(0.0);
}

// Voxel c as tsdf_trilinear counts it: (tsdf, 1) where observed, (0, 0) outside or unobserved.
vec2 counted_voxel(ivec3 c, uint n) {
  if (outside_volume(c, n)) return vec2(0.0);
  return counted(tsdf_word(voxel_index(c, n)));
}

// Bilinear blend of four counted voxels: a at (0, 0), b at (1, 0), c at (0, 1), d at (1, 1).
vec2 blend4(vec2 a, vec2 b, vec2 c, vec2 d, vec2 f) { return mix(mix(a, b, f.x), mix(c, d, f.x), f.y); }

// The face of four voxels o, o + u, o + v, o + u + v, blended by f.
vec2 voxel_face(ivec3 o, ivec3 u, ivec3 v, vec2 f, uint n) {
  return blend4(counted_voxel(o, n), counted_voxel(o + u, n), counted_voxel(o + v, n),
                counted_voxel(o + u + v, n), f);
}

// What tsdf_trilinear returns for a blended (sum of w tsdf, sum of w) over observed voxels.
float trusted_tsdf(vec2 s) { return s.y >= 0.25 ? s.x / s.y : 1.0; }

// Trilinear colour at the cell fractions f of the cell's eight voxels (index bit 0: +x, bit 1:
// +y, bit 2: +z), over those with colour weight > 0.
vec3 cell_colour(const uvec2 cell[8], vec3 f) {
  vec3 sum = vec3(0.0);
  float total = 0.0;
  for (int i = 0; i < 8; ++i) {
    const vec4 rgbw = unpackUnorm4x8(cell[i].y);
    if (rgbw.w <= 0.0) continue;
    const vec3 w = mix(1.0 - f, f, vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1));
    sum += w.x * w.y * w.z * rgbw.rgb;
    total += w.x * w.y * w.z;
  }
  return total > 0.0 ? sum / total : vec3(0.0);
}

// Central differences of the trilinear tsdf one voxel either way along x, y and z: what six
// tsdf_trilinear(pos +- e) calls give (the ray caster's normal), from the 32 voxels those
// samples cover instead of 48 reads. The samples share the cell's fractions; along each axis
// a sample blends two faces of four voxels, and the cell's own eight give the inner faces.
// Those eight also give the trilinear colour at pos, returned in `colour`, so that shading a
// hit reads 32 voxels rather than 40.
vec3 tsdf_gradient(vec3 pos, uint n, out vec3 colour) {
  const vec3 q = pos - 0.5;
  const ivec3 b = ivec3(floor(q));
  const vec3 f = q - vec3(b);
  const ivec3 x = ivec3(1, 0, 0), y = ivec3(0, 1, 0), z = ivec3(0, 0, 1);
  uvec2 cell[8];
  for (int i = 0; i < 8; ++i) cell[i] = voxel_or_empty(b + ivec3(i & 1, (i >> 1) & 1, (i >> 2) & 1), n);
  colour = cell_colour(cell, f);
  const vec2 c000 = counted(cell[0].x), c100 = counted(cell[1].x);
  const vec2 c010 = counted(cell[2].x), c110 = counted(cell[3].x);
  const vec2 c001 = counted(cell[4].x), c101 = counted(cell[5].x);
  const vec2 c011 = counted(cell[6].x), c111 = counted(cell[7].x);
  const vec2 x0 = blend4(c000, c010, c001, c011, f.yz), x1 = blend4(c100, c110, c101, c111, f.yz);
  const vec2 y0 = blend4(c000, c100, c001, c101, f.xz), y1 = blend4(c010, c110, c011, c111, f.xz);
  const vec2 z0 = blend4(c000, c100, c010, c110, f.xy), z1 = blend4(c001, c101, c011, c111, f.xy);
  const vec2 x_below = voxel_face(b - x, y, z, f.yz, n), x_above = voxel_face(b + 2 * x, y, z, f.yz, n);
  const vec2 y_below = voxel_face(b - y, x, z, f.xz, n), y_above = voxel_face(b + 2 * y, x, z, f.xz, n);
  const vec2 z_below = voxel_face(b - z, x, y, f.xy, n), z_above = voxel_face(b + 2 * z, x, y, f.xy, n);
  return vec3(trusted_tsdf(mix(x1, x_above, f.x)) - trusted_tsdf(mix(x_below, x0, f.x)),
              trusted_tsdf(mix(y1, y_above, f.y)) - trusted_tsdf(mix(y_below, y0, f.y)),
              trusted_tsdf(mix(z1, z_above, f.z)) - trusted_tsdf(mix(z_below, z0, f.z)));
}

#endif
