#version 460
// Where a ray cast's rays may meet a surface, per tile of SLAMM_RAY_TILE^2 pixels: one
// invocation per brick that holds a surface (flag set) projects its eight corners into the
// virtual camera and widens the depth range [near, far] of every tile its projection covers.
// raycast.comp samples the tsdf only inside such bricks (it leaps over the others), so a ray
// can start at its tile's near and stop at its far without changing what it finds, and a tile
// no surface brick covers is a miss without a step. Depths are camera z, the ray parameter t;
// ranges hold float bits (positive floats order as their bits): first the tiles' nears
// (cleared to +inf), then their fars (cleared to 0).
#extension GL_GOOGLE_include_directive : require
#include "slamm_index.glsl"
#include "tsdf_voxel.glsl"

layout(push_constant) uniform PushBlock { TsdfViewPush p; };
layout(std430, binding = 0) readonly buffer Flags { uint flags[]; };
layout(std430, binding = 1) buffer Ranges { uint ranges[]; };

void main() {
  const uint bricks = p.n / SLAMM_BRICK;
  const uint id = slamm_linear_index();
  if (id >= bricks * bricks * bricks || flags[id] == 0u) return;
  const uvec3 brick = uvec3(id % bricks, (id / bricks) % bricks, id / (bricks * bricks));
  const float side = float(SLAMM_BRICK) * p.voxel_size;
  float z_min = 1e30, z_max = -1e30;
  vec2 lo = vec2(1e30), hi = vec2(-1e30);
  bool straddles = false;
  for (int i = 0; i < 8; ++i) {
    const vec3 corner = (vec3(brick) + vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1)) * side;
    const vec3 c = transform_point(p.camera_from_volume, corner);
    z_min = min(z_min, c.z);
    z_max = max(z_max, c.z);
    if (c.z <= p.near_plane) {
      straddles = true;
      continue;
    }
    const vec2 uv = vec2(p.intrinsics.x * c.x / c.z + p.intrinsics.z, p.intrinsics.y * c.y / c.z + p.intrinsics.w);
    lo = min(lo, uv);
    hi = max(hi, uv);
  }
  if (z_max <= p.near_plane || z_min >= p.far_plane) return;
  const vec2 size = vec2(p.image_size);
  if (straddles) {
    // Part of it lies behind the near plane, whose rays start there: every tile may see it.
    lo = vec2(0.0);
    hi = size - 1.0;
    z_min = p.near_plane;
  }
  // Rays pass through pixel centres at integer coordinates; the projection of a convex brick
  // in front of the camera is the hull of its corners' projections.
  lo = max(floor(lo), vec2(0.0));
  hi = min(ceil(hi), size - 1.0);
  if (lo.x > hi.x || lo.y > hi.y) return;
  const uvec2 tiles = (p.image_size + SLAMM_RAY_TILE - 1) / SLAMM_RAY_TILE;
  const uvec2 tile_lo = uvec2(lo) / SLAMM_RAY_TILE, tile_hi = uvec2(hi) / SLAMM_RAY_TILE;
  const uint near_bits = floatBitsToUint(max(z_min, 0.0)), far_bits = floatBitsToUint(z_max);
  for (uint ty = tile_lo.y; ty <= tile_hi.y; ++ty) {
    for (uint tx = tile_lo.x; tx <= tile_hi.x; ++tx) {
      const uint t = ty * tiles.x + tx;
      atomicMin(ranges[t], near_bits);
      atomicMax(ranges[tiles.x * tiles.y + t], far_bits);
    }
  }
}
