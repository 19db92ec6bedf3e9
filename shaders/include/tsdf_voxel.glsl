// Voxel storage of a TSDF volume, reached through its buffer device address so that one code
// path serves 64^3 and 512^3 (1 GiB, beyond any storage-buffer binding on lavapipe).
//
// A voxel is 8 bytes: x = packHalf2x16(tsdf, weight), y = packUnorm4x8(r, g, b, colour weight/255).
// All-zero is "never observed" (weight 0): a volume is cleared with vkCmdFillBuffer(0), and
// readers treat weight 0 as free space (tsdf 1). Voxels are stored brick-major: the 512 voxels
// of each 8^3 brick are contiguous. host/slam/tsdf_reference.cpp mirrors every function here.
#ifndef SLAMM_TSDF_VOXEL_GLSL
#define SLAMM_TSDF_VOXEL_GLSL

#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

#include "tsdf_push.h"

layout(buffer_reference, std430, buffer_reference_align = 8) buffer Voxels { uvec2 v[]; };

uint voxel_index(ivec3 c, uint n) {
  const uint bricks = n / SLAMM_BRICK;
  const uvec3 b = uvec3(c) / SLAMM_BRICK;
  const uvec3 l = uvec3(c) % SLAMM_BRICK;
  return ((b.z * bricks + b.y) * bricks + b.x) * SLAMM_BRICK_VOXELS +
         (l.z * SLAMM_BRICK + l.y) * SLAMM_BRICK + l.x;
}

// (tsdf, weight); weight 0 reads as free space.
vec2 voxel_tsdf(uvec2 voxel) {
  const vec2 fw = unpackHalf2x16(voxel.x);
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
