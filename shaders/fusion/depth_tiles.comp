#version 460
// Summarises a metric depth image for brick culling: per 16x16 tile, the nearest and the
// farthest valid depth ((0, 0) when the tile has none).
#extension GL_GOOGLE_include_directive : require
#include "slamm_workgroup.glsl"
#include "tsdf_push.h"

layout(push_constant) uniform PushBlock { TsdfViewPush p; };
layout(std430, binding = 0) readonly buffer Depth { float depth[]; };
layout(std430, binding = 1) writeonly buffer Tiles { vec2 tiles[]; };

void main() {
  const uvec2 tile = gl_GlobalInvocationID.xy;
  const uvec2 count = (p.image_size + SLAMM_DEPTH_TILE - 1) / SLAMM_DEPTH_TILE;
  if (tile.x >= count.x || tile.y >= count.y) return;
  const uvec2 lo = tile * SLAMM_DEPTH_TILE;
  const uvec2 hi = min(lo + SLAMM_DEPTH_TILE, p.image_size);
  float near = 1e30, far = 0.0;
  for (uint y = lo.y; y < hi.y; ++y) {
    for (uint x = lo.x; x < hi.x; ++x) {
      const float d = depth[y * p.image_size.x + x];
      if (d > 0.0) {
        near = min(near, d);
        far = max(far, d);
      }
    }
  }
  tiles[tile.y * count.x + tile.x] = far > 0.0 ? vec2(near, far) : vec2(0.0);
}
