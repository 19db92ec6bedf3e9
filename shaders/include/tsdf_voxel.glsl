// Voxel storage of a TSDF volume, written through its buffer device address so that one code
// path serves 64^3 and 512^3 (1 GiB, beyond any storage-buffer binding on lavapipe), and read
// through two texel views of it, one per word array (TsdfVolume::tsdf_words/colour_words).
//
// A voxel is two words, x = packHalf2x16(tsdf, weight) and y = packUnorm4x8(r, g, b, colour
// weight/255), kept in two arrays of n^3 words: the tsdf words, then the colour words. Ray
// casting reads almost only tsdf words and is bound by those reads; apart, a cache line holds
// twice as many of them. All-zero is "never observed" (weight 0): a volume is cleared with
// vkCmdFillBuffer(0), and readers treat weight 0 as free space (tsdf 1). Voxels are stored
// brick-major: the 512 voxels of each 8^3 brick are contiguous in each array.
// host/slam/tsdf_reference.cpp mirrors every function here.
#ifndef SLAMM_TSDF_VOXEL_GLSL
#define SLAMM_TSDF_VOXEL_GLSL

#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

#include "tsdf_push.h"

layout(buffer_reference, std430, buffer_reference_align = 4) buffer Voxels { uint v[]; };

// Brick b's place among the (n / SLAMM_BRICK)^3 bricks (its flag's index, TsdfVolume::brick_flags).
uint brick_index(uvec3 b, uint n) {
  const uint bricks = n / SLAMM_BRICK;
  return (b.z * bricks + b.y) * bricks + b.x;
}
// Voxel c's place among its brick's voxels.
uint voxel_in_brick(uvec3 c) {
  const uvec3 l = c % SLAMM_BRICK;
  return (l.z * SLAMM_BRICK + l.y) * SLAMM_BRICK + l.x;
}
uint voxel_index(ivec3 c, uint n) {
  return brick_index(uvec3(c) / SLAMM_BRICK, n) * SLAMM_BRICK_VOXELS + voxel_in_brick(uvec3(c));
}

// Where voxel `index` of a volume of n^3 keeps its colour word (its tsdf word is v[index]).
uint colour_word(uint index, uint n) { return n * n * n + index; }

// (tsdf, weight) of a tsdf word; weight 0 reads as free space.
vec2 voxel_tsdf(uint word) {
  const vec2 fw = unpackHalf2x16(word);
  return fw.y > 0.0 ? fw : vec2(1.0, 0.0);
}

// Rigid 3x4 transforms stored as three rows.
vec3 transform_point(const vec4 rows[3], vec3 p) {
  return vec3(dot(rows[0], vec4(p, 1.0)), dot(rows[1], vec4(p, 1.0)), dot(rows[2], vec4(p, 1.0)));
}
vec3 rotate_vector(const vec4 rows[3], vec3 v) {
  return vec3(dot(rows[0].xyz, v), dot(rows[1].xyz, v), dot(rows[2].xyz, v));
}
// The inverse of a rigid transform: x = R^T (y - t); R^T v sums the rows weighted by v.
vec3 inverse_rotate_vector(const vec4 rows[3], vec3 v) {
  return rows[0].xyz * v.x + rows[1].xyz * v.y + rows[2].xyz * v.z;
}
vec3 inverse_transform_point(const vec4 rows[3], vec3 p) {
  return inverse_rotate_vector(rows, p - vec3(rows[0].w, rows[1].w, rows[2].w));
}

#endif
