#version 460
// Summarises a metric depth image for brick culling, per tile of SLAMM_DEPTH_TILE^2
// pixels: (front, far, along, reach).
// far is the farthest valid depth and along the smallest |n . ray| of its valid pixels, the
// factor F turns a depth difference into a signed distance with (see integrate.comp): the band
// behind a surface that fusion updates is mu / that factor deep, 1-2 mu on surfaces facing the
// camera and 5 mu only where they are seen at a grazing angle. front is the nearest depth at
// which a voxel may still be in front of a pixel's band rather than in free space: d - mu -
// mu / factor, the least over the tile; a voxel's depth is the pixel's, or interpolated between
// four pixels that agree within mu, so at least d - mu, and its factor at least the pixel's
// less the change of the ray across half a pixel. reach is the farthest depth at which a voxel
// whose nearest pixel lies in the tile may still be updated: d + mu + mu / factor, the most
// over the tile, the mirror of front. It is per pixel where far + mu / along pairs the tile's
// farthest depth with its most grazing normal: at an object's edge those are different pixels
// (the wall behind, the object's silhouette), and the pair reaches up to 5 mu behind the wall.
// (0, 0, 1, 0) when the tile has no valid depth.
// With a mask (flags bit 0) a pixel counts only within one pixel of a pixel the mask lets
// through: integrate.comp gates a voxel by its nearest pixel and interpolates depth from the
// 2x2 cell around its projection, so a tile of masked-out pixels updates nothing and its depth
// must not keep bricks (an object's mask or a moved region is a small part of the frame).
#extension GL_GOOGLE_include_directive : require
#include "slamm_workgroup.glsl"
#include "tsdf_push.h"

layout(push_constant) uniform PushBlock { TsdfViewPush p; };
// Inputs are texel buffers (engine/texel_view.h says why).
layout(binding = 0, r32f) uniform readonly imageBuffer depth;
layout(binding = 1, rgba32f) uniform readonly imageBuffer normal;
layout(std430, binding = 2) writeonly buffer Tiles { vec4 tiles[]; };
layout(binding = 3, r32ui) uniform readonly uimageBuffer mask;

// Whether fusion may read pixel (x, y): the mask lets it or a neighbour through.
bool readable(uint x, uint y) {
  if ((p.flags & 1u) == 0u) return true;
  const uint x0 = max(x, 1u) - 1u, y0 = max(y, 1u) - 1u;
  const uint x1 = min(x + 1u, p.image_size.x - 1u), y1 = min(y + 1u, p.image_size.y - 1u);
  for (uint v = y0; v <= y1; ++v) {
    for (uint u = x0; u <= x1; ++u) {
      if (imageLoad(mask, int(v * p.image_size.x + u)).x != 0u) return true;
    }
  }
  return false;
}

void main() {
  const uvec2 tile = gl_GlobalInvocationID.xy;
  const uvec2 count = (p.image_size + SLAMM_DEPTH_TILE - 1) / SLAMM_DEPTH_TILE;
  if (tile.x >= count.x || tile.y >= count.y) return;
  const uvec2 lo = tile * SLAMM_DEPTH_TILE;
  const uvec2 hi = min(lo + SLAMM_DEPTH_TILE, p.image_size);
  const float margin = 1.0 / p.intrinsics.x + 1.0 / p.intrinsics.y;
  float far = 0.0, along = 1.0, front = 1e30, reach = 0.0;
  for (uint y = lo.y; y < hi.y; ++y) {
    for (uint x = lo.x; x < hi.x; ++x) {
      const uint i = y * p.image_size.x + x;
      const float d = imageLoad(depth, int(i)).x;
      if (d > 0.0 && readable(x, y)) {
        far = max(far, d);
        const vec4 n = imageLoad(normal, int(i));
        const vec3 ray = vec3((float(x) - p.intrinsics.z) / p.intrinsics.x, (float(y) - p.intrinsics.w) / p.intrinsics.y, 1.0);
        const float a = n.w > 0.0 ? abs(dot(n.xyz, ray)) : 1.0;
        along = min(along, a);
        const float factor = n.w > 0.0 ? max(a - margin, SLAMM_MIN_SDF_COS) : 1.0;
        front = min(front, d - p.truncation - p.truncation / factor);
        reach = max(reach, d + p.truncation + p.truncation / factor);
      }
    }
  }
  tiles[tile.y * count.x + tile.x] = far > 0.0 ? vec4(front, far, along, reach) : vec4(0.0, 0.0, 1.0, 0.0);
}
