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

// voxel_index() is a sum of one part per axis (brick-major: a brick's index times its 512
// voxels, plus the voxel's place in the brick), so the samples below, which read blocks of
// voxels, compute each axis' parts once and each voxel's index with two additions: on
// lavapipe the index arithmetic of each voxel read cost about as much as the read.
struct AxisParts {
  uvec4 part;    // of the coordinates a, a + 1, a + 2, a + 3
  bvec4 inside;  // within [0, n)
};
AxisParts axis_parts(int a, uint brick_stride, uint voxel_stride, uint n) {
  const uvec4 c = uvec4(ivec4(a) + ivec4(0, 1, 2, 3));  // a negative coordinate wraps past n
  return AxisParts((c / SLAMM_BRICK) * brick_stride + (c % SLAMM_BRICK) * voxel_stride, lessThan(c, uvec4(n)));
}
struct BlockParts {
  AxisParts x, y, z;
};
// The parts of the 4^3 voxels from `first` on.
BlockParts block_parts(ivec3 first, uint n) {
  const uint bricks = n / SLAMM_BRICK;
  return BlockParts(axis_parts(first.x, SLAMM_BRICK_VOXELS, 1u, n),
                    axis_parts(first.y, SLAMM_BRICK_VOXELS * bricks, SLAMM_BRICK, n),
                    axis_parts(first.z, SLAMM_BRICK_VOXELS * bricks * bricks, SLAMM_BRICK * SLAMM_BRICK, n));
}
bool block_inside(BlockParts b, int i, int j, int k) { return b.x.inside[i] && b.y.inside[j] && b.z.inside[k]; }
// The index of the block's voxel (i, j, k); 0 stands in outside the volume, so that no read
// leaves it (lavapipe reads in every lane of a register, the ones a condition masks included).
uint block_index(BlockParts b, int i, int j, int k) {
  return block_inside(b, i, j, k) ? b.x.part[i] + b.y.part[j] + b.z.part[k] : 0u;
}
// The voxel's tsdf word (and colour word), 0 (never observed) outside the volume.
uint block_tsdf_word(BlockParts b, int i, int j, int k) {
  const uint word = tsdf_word(block_index(b, i, j, k));
  return block_inside(b, i, j, k) ? word : 0u;
}
uvec2 block_voxel_words(BlockParts b, int i, int j, int k) {
  const uvec2 words = voxel_words(block_index(b, i, j, k));
  return block_inside(b, i, j, k) ? words : uvec2(0u);
}

// (tsdf, 1) of an observed voxel's tsdf word, (0, 0) of an unobserved one: as tsdf_trilinear
// counts it.
vec2 counted(uint tsdf_word) {
  const vec2 fw = unpackHalf2x16(tsdf_word);
  return fw.y > 0.0 ? vec2(fw.x, 1.0) : vec2(0.0);
}

// s = (sum of w tsdf, sum of w) with a counted voxel c of trilinear weight w added.
vec2 weighted(vec2 s, vec2 c, float w) { return s + w * c; }

// Trilinear tsdf over the observed voxels among the eight around pos (their weights
// renormalised), and whether that is trustworthy: observed voxels must carry at least a
// quarter of the interpolation weight. Unobserved space - behind the truncation band, or where
// a depth pixel dropped out - must neither fake a surface nor punch a hole next to one.
vec2 tsdf_trilinear(vec3 pos, uint n) {
  const vec3 q = pos - 0.5;
  const ivec3 base = ivec3(floor(q));
  const vec3 f = q - vec3(base);
  const vec3 g = 1.0 - f;
  const BlockParts b = block_parts(base, n);
  vec2 s = vec2(0.0);  // (sum of w tsdf, sum of w) over the observed voxels
  s = weighted(s, counted(block_tsdf_word(b, 0, 0, 0)), g.x * g.y * g.z);
  s = weighted(s, counted(block_tsdf_word(b, 1, 0, 0)), f.x * g.y * g.z);
  s = weighted(s, counted(block_tsdf_word(b, 0, 1, 0)), g.x * f.y * g.z);
  s = weighted(s, counted(block_tsdf_word(b, 1, 1, 0)), f.x * f.y * g.z);
  s = weighted(s, counted(block_tsdf_word(b, 0, 0, 1)), g.x * g.y * f.z);
  s = weighted(s, counted(block_tsdf_word(b, 1, 0, 1)), f.x * g.y * f.z);
  s = weighted(s, counted(block_tsdf_word(b, 0, 1, 1)), g.x * f.y * f.z);
  s = weighted(s, counted(block_tsdf_word(b, 1, 1, 1)), f.x * f.y * f.z);
  return s.y >= 0.25 ? vec2(s.x / s.y, 1.0) : vec2(1.0, 0.0);
}

// Bilinear blend of four counted voxels: a at (0, 0), b at (1, 0), c at (0, 1), d at (1, 1).
vec2 blend4(vec2 a, vec2 b, vec2 c, vec2 d, vec2 f) { return mix(mix(a, b, f.x), mix(c, d, f.x), f.y); }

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

// The four counted voxels of the block at `layer` along x (block_face_x), y or z, the other
// two axes at 1 and 2, blended over those two axes by f (f.x the first of them).
vec2 block_face_x(BlockParts b, int layer, vec2 f) {
  return blend4(counted(block_tsdf_word(b, layer, 1, 1)), counted(block_tsdf_word(b, layer, 2, 1)),
                counted(block_tsdf_word(b, layer, 1, 2)), counted(block_tsdf_word(b, layer, 2, 2)), f);
}
vec2 block_face_y(BlockParts b, int layer, vec2 f) {
  return blend4(counted(block_tsdf_word(b, 1, layer, 1)), counted(block_tsdf_word(b, 2, layer, 1)),
                counted(block_tsdf_word(b, 1, layer, 2)), counted(block_tsdf_word(b, 2, layer, 2)), f);
}
vec2 block_face_z(BlockParts b, int layer, vec2 f) {
  return blend4(counted(block_tsdf_word(b, 1, 1, layer)), counted(block_tsdf_word(b, 2, 1, layer)),
                counted(block_tsdf_word(b, 1, 2, layer)), counted(block_tsdf_word(b, 2, 2, layer)), f);
}

// Central differences of the trilinear tsdf one voxel either way along x, y and z: what six
// tsdf_trilinear(pos +- e) calls give (the ray caster's normal), from the 32 voxels those
// samples cover instead of 48 reads. The samples share the cell's fractions; along each axis
// a sample blends two faces of four voxels, and the cell's own eight give the inner faces.
// Those eight also give the trilinear colour at pos, returned in `colour`, so that shading a
// hit reads 32 voxels rather than 40. The voxels are those of the 4^3 block from the cell's
// first voxel less one along each axis (the cell is the block's (1..2)^3).
vec3 tsdf_gradient(vec3 pos, uint n, out vec3 colour) {
  const vec3 q = pos - 0.5;
  const ivec3 base = ivec3(floor(q));
  const vec3 f = q - vec3(base);
  const BlockParts b = block_parts(base - 1, n);
  uvec2 cell[8];
  for (int i = 0; i < 8; ++i) cell[i] = block_voxel_words(b, 1 + (i & 1), 1 + ((i >> 1) & 1), 1 + ((i >> 2) & 1));
  colour = cell_colour(cell, f);
  const vec2 c000 = counted(cell[0].x), c100 = counted(cell[1].x);
  const vec2 c010 = counted(cell[2].x), c110 = counted(cell[3].x);
  const vec2 c001 = counted(cell[4].x), c101 = counted(cell[5].x);
  const vec2 c011 = counted(cell[6].x), c111 = counted(cell[7].x);
  const vec2 x0 = blend4(c000, c010, c001, c011, f.yz), x1 = blend4(c100, c110, c101, c111, f.yz);
  const vec2 y0 = blend4(c000, c100, c001, c101, f.xz), y1 = blend4(c010, c110, c011, c111, f.xz);
  const vec2 z0 = blend4(c000, c100, c010, c110, f.xy), z1 = blend4(c001, c101, c011, c111, f.xy);
  const vec2 x_below = block_face_x(b, 0, f.yz), x_above = block_face_x(b, 3, f.yz);
  const vec2 y_below = block_face_y(b, 0, f.xz), y_above = block_face_y(b, 3, f.xz);
  const vec2 z_below = block_face_z(b, 0, f.xy), z_above = block_face_z(b, 3, f.xy);
  return vec3(trusted_tsdf(mix(x1, x_above, f.x)) - trusted_tsdf(mix(x_below, x0, f.x)),
              trusted_tsdf(mix(y1, y_above, f.y)) - trusted_tsdf(mix(y_below, y0, f.y)),
              trusted_tsdf(mix(z1, z_above, f.z)) - trusted_tsdf(mix(z_below, z0, f.z)));
}

#endif
