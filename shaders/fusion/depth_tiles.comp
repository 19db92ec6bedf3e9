#version 460
// Summarises a metric depth image for brick culling, per tile of SLAMM_DEPTH_TILE^2 pixels,
// in three vec4: (front, reach) of the tile's nearer pixels and of its farther ones, then
// (far, along, slab), then (axis, 0). far is the farthest valid depth and along the smallest
// |n . ray| of its valid pixels, the factor F turns a depth difference into a signed distance
// with (see integrate.comp): the band behind a surface that fusion updates is mu / that factor
// deep, 1-2 mu on surfaces facing the camera and 5 mu only where they are seen at a grazing
// angle. A voxel whose nearest pixel has depth d is updated only at depths within
// d -+ (mu + mu / factor): its depth is the pixel's, or interpolated between four pixels that
// agree within mu, and its factor at least the pixel's less the change of the ray across half
// a pixel. front is the least of those near ends over the pixels, reach the most of the far
// ends; a tile with no valid depth has reach 0 and far 0.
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
// The whole frame's bounds, as float bits (non-negative floats order as their bits): the least
// front (no less than 0: voxels behind the camera are not fused) and the most reach over its
// tiles. Cleared by the host to +inf and 0. A brick over more tiles than culling reads (near the
// camera) is judged by these.
layout(std430, binding = 4) buffer FrameBounds { uint frame_bounds[]; };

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

// A pixel's part in its tile's bounds: its depth d, ray, |n . ray|, and the depth range in which
// a voxel whose nearest pixel it is may be updated, d -+ (mu + mu / factor) (front and reach
// above). False where the pixel holds no depth fusion may read.
bool pixel_band(uint x, uint y, float margin, out float d, out vec3 ray, out float along, out vec2 band) {
  const uint i = y * p.image_size.x + x;
  d = imageLoad(depth, int(i)).x;
  if (d <= 0.0 || !readable(x, y)) return false;
  const vec4 n = imageLoad(normal, int(i));
  ray = vec3((float(x) - p.intrinsics.z) / p.intrinsics.x, (float(y) - p.intrinsics.w) / p.intrinsics.y, 1.0);
  along = n.w > 0.0 ? abs(dot(n.xyz, ray)) : 1.0;
  const float factor = n.w > 0.0 ? max(along - margin, SLAMM_MIN_SDF_COS) : 1.0;
  const float extent = p.truncation + p.truncation / factor;
  band = vec2(d - extent, d + extent);
  return true;
}

void main() {
  const uvec2 tile = gl_GlobalInvocationID.xy;
  const uvec2 count = (p.image_size + SLAMM_DEPTH_TILE - 1) / SLAMM_DEPTH_TILE;
  if (tile.x >= count.x || tile.y >= count.y) return;
  const uvec2 lo = tile * SLAMM_DEPTH_TILE;
  const uvec2 hi = min(lo + SLAMM_DEPTH_TILE, p.image_size);
  const float margin = 1.0 / p.intrinsics.x + 1.0 / p.intrinsics.y;
  // First the depth range and the mean normal, which the bounds below split and project by.
  float nearest = 1e30, far = 0.0;
  vec3 normal_sum = vec3(0.0);
  for (uint y = lo.y; y < hi.y; ++y) {
    for (uint x = lo.x; x < hi.x; ++x) {
      const uint i = y * p.image_size.x + x;
      const float d = imageLoad(depth, int(i)).x;
      if (d > 0.0 && readable(x, y)) {
        nearest = min(nearest, d);
        far = max(far, d);
        const vec4 n = imageLoad(normal, int(i));
        if (n.w > 0.0) normal_sum += n.xyz;
      }
    }
  }
  const uint t = tile.y * count.x + tile.x;
  if (far <= 0.0) {
    tiles[3 * t] = vec4(1e30, 0.0, 1e30, 0.0);
    tiles[3 * t + 1] = vec4(0.0, 1.0, 0.0, 0.0);
    return;
  }
  // Front and reach of the pixels nearer and farther than the middle of the depth range apart:
  // a tile across an object's edge holds two surfaces, and a brick between them meets neither.
  const float split = 0.5 * (nearest + far);
  vec4 clusters = vec4(1e30, 0.0, 1e30, 0.0);
  // The slab along the tile's mean normal a that holds every voxel the tile's pixels may update:
  // such a voxel lies on the ray of a point within half a pixel of its pixel's centre, at a
  // depth z in the pixel's band, so a . V is z (a . ray) within z * margin / 2. On a plane that
  // is a slab a few mu thick, where the depth range [front, reach] of a tile of a floor seen
  // at a grazing angle takes in every brick above the floor too. Any axis bounds the voxels;
  // the mean normal makes the slab thin.
  const vec3 axis = length(normal_sum) > 1e-3 ? normalize(normal_sum) : vec3(0.0, 0.0, -1.0);
  vec2 slab = vec2(1e30, -1e30);
  float along = 1.0;
  for (uint y = lo.y; y < hi.y; ++y) {
    for (uint x = lo.x; x < hi.x; ++x) {
      float d, a;
      vec3 ray;
      vec2 band;
      if (pixel_band(x, y, margin, d, ray, a, band)) {
        along = min(along, a);
        if (d < split) {
          clusters.xy = vec2(min(clusters.x, band.x), max(clusters.y, band.y));
        } else {
          clusters.zw = vec2(min(clusters.z, band.x), max(clusters.w, band.y));
        }
        const float k = dot(axis, ray);
        const float z_lo = max(band.x, 0.0);  // voxels behind the camera are not fused
        const float lateral = band.y * 0.5 * margin;
        slab.x = min(slab.x, min(z_lo * k, band.y * k) - lateral);
        slab.y = max(slab.y, max(z_lo * k, band.y * k) + lateral);
      }
    }
  }
  tiles[3 * t] = clusters;
  atomicMin(frame_bounds[0], floatBitsToUint(max(min(clusters.x, clusters.z), 0.0)));
  atomicMax(frame_bounds[1], floatBitsToUint(max(clusters.y, clusters.w)));
  tiles[3 * t + 1] = vec4(far, along, slab);
  tiles[3 * t + 2] = vec4(axis, 0.0);
}
