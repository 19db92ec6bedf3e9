#version 460
// Brick culling for fusion: one invocation per 8^3 brick. A brick is kept when it may hold a
// voxel that the frame updates - inside the view frustum and not entirely behind the
// truncation band of the depth it projects onto (the band reaches mu / max(|n . ray|,
// SLAMM_MIN_SDF_COS) along the ray, with the smallest |n . ray| of the tiles it covers, less
// the change of the ray across half a pixel: a voxel takes its normal from its nearest pixel
// and its depth from up to four). Free space in front of the band is fused only in bricks that
// held a surface before the frame (integrate.comp), so a brick whose flag is 0 and that lies
// wholly in front of the band of every pixel it covers is not kept either: that is the frustum
// between the camera and the surface (unless the volume fuses free space everywhere, flags bit
// 2). Kept brick ids are appended to the list: list[0] = count, list[4...] = ids, with
// SLAMM_BRICK_FUSES_FREE_SPACE set where fusion updates the brick's free space.
#extension GL_GOOGLE_include_directive : require
#include "slamm_index.glsl"
#include "tsdf_voxel.glsl"

layout(push_constant) uniform PushBlock { TsdfViewPush p; };
// Three vec4 per tile (depth_tiles.comp): (front, reach) of its nearer and of its farther
// pixels, (far, along, slab), (axis, 0).
layout(std430, binding = 0) readonly buffer Tiles { vec4 tiles[]; };
layout(std430, binding = 1) buffer List { uint list[]; };
// Brick flags: read, and a kept brick's is cleared here and set again by integrate.comp if it
// still holds a surface after the frame.
layout(std430, binding = 2) buffer Flags { uint flags[]; };
// The frame's least front and most reach over all its tiles, as float bits (depth_tiles.comp).
layout(std430, binding = 3) readonly buffer FrameBounds { uint frame_bounds[]; };

// A brick covering more tiles than this is kept without looking at them (it is near the camera,
// and the frame's bounds did not drop it).
const uint kMaxTiles = 256;

// Whether the brick (its corners in the camera frame) meets the slab of the tile's voxels along
// the tile's axis (depth_tiles.comp); the brick is convex, so its extent along the axis is its
// corners'.
bool in_slab(uint tile, vec2 slab, const vec3 corners[8]) {
  const vec3 axis = tiles[3 * tile + 2].xyz;
  float lo = 1e30, hi = -1e30;
  for (int i = 0; i < 8; ++i) {
    const float s = dot(axis, corners[i]);
    lo = min(lo, s);
    hi = max(hi, s);
  }
  return hi + 1e-4 >= slab.x && lo - 1e-4 <= slab.y;
}

bool keep(uvec3 brick, bool fuses_free_space) {
  float z_min = 1e30, z_max = -1e30;
  vec2 lo = vec2(1e30), hi = vec2(-1e30);
  bool straddles = false;
  // The corners of the hull of the brick's voxel centres (half a voxel inside its faces), in the
  // camera frame: fusion updates voxel centres only, and the hull's bounds are tighter.
  vec3 corners[8];
  for (int i = 0; i < 8; ++i) {
    const vec3 corner =
        (vec3(brick) * float(SLAMM_BRICK) + 0.5 + vec3(i & 1, (i >> 1) & 1, (i >> 2) & 1) * float(SLAMM_BRICK - 1)) * p.voxel_size;
    const vec3 c = transform_point(p.camera_from_volume, corner);
    corners[i] = c;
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
  const float band = p.truncation / SLAMM_MIN_SDF_COS;
  if (z_max <= p.near_plane || z_min >= p.far_plane + band) return false;
  const vec2 size = vec2(p.image_size);
  if (straddles) {
    lo = vec2(0.0);
    hi = size - 1.0;
  }
  // One pixel of margin: voxels take the nearest pixel of their projection.
  lo = max(floor(lo) - 1.0, vec2(0.0));
  hi = min(ceil(hi) + 1.0, size - 1.0);
  if (lo.x > hi.x || lo.y > hi.y) return false;
  const uvec2 tile_lo = uvec2(lo) / SLAMM_DEPTH_TILE, tile_hi = uvec2(hi) / SLAMM_DEPTH_TILE;
  const uvec2 tile_count = (p.image_size + SLAMM_DEPTH_TILE - 1) / SLAMM_DEPTH_TILE;
  // Behind every pixel's reach, or (where free space is not fused) in front of every pixel's
  // front, nothing is updated: this decides the bricks near the camera, over too many tiles to read.
  if (z_min > uintBitsToFloat(frame_bounds[1])) return false;
  if (!fuses_free_space && z_max + 1e-4 <= uintBitsToFloat(frame_bounds[0])) return false;
  if ((tile_hi.x - tile_lo.x + 1) * (tile_hi.y - tile_lo.y + 1) > kMaxTiles) return true;
  // Two bounds, each enough to drop the brick. Over all the tiles taken together: the nearest
  // front, the farthest depth and the most grazing normal, taken apart (a voxel's depth and
  // normal may come from pixels in different tiles). And tile by tile: a voxel's nearest pixel
  // lies in one of the tiles, which bounds it by its own front and reach (depth_tiles.comp), so
  // a brick in the gap between a near surface in one tile and a far one in another, or behind
  // a wall where only the object's silhouette in front of it is grazing, is dropped; and, where
  // free space is not fused, by the tile's slab, so a brick above a floor seen at a grazing
  // angle, inside the floor's depth range but off its band, is dropped too.
  float front = 1e30, far = 0.0, along = 1.0;
  bool a_tile_reaches = false;
  for (uint ty = tile_lo.y; ty <= tile_hi.y; ++ty) {
    for (uint tx = tile_lo.x; tx <= tile_hi.x; ++tx) {
      const uint tile = ty * tile_count.x + tx;
      const vec4 c = tiles[3 * tile];           // (front, reach) of the nearer, of the farther pixels
      const vec4 bounds = tiles[3 * tile + 1];  // (far, along, slab)
      if (bounds.x > 0.0) {
        front = min(front, min(c.x, c.z));
        far = max(far, bounds.x);
        along = min(along, bounds.y);
        const bool near_part = z_min <= c.y && z_max + 1e-4 > c.x, far_part = z_min <= c.w && z_max + 1e-4 > c.z;
        const bool reaches = fuses_free_space ? z_min <= max(c.y, c.w)
                                              : (near_part || far_part) && in_slab(tile, bounds.zw, corners);
        a_tile_reaches = a_tile_reaches || reaches;
      }
    }
  }
  if (far <= 0.0 || !a_tile_reaches) return false;
  const float margin = 1.0 / p.intrinsics.x + 1.0 / p.intrinsics.y;
  const float behind = p.truncation / max(along - margin, SLAMM_MIN_SDF_COS);
  if (z_min > far + behind) return false;
  // In front of every pixel's band (the tiles' front, see depth_tiles.comp) each voxel's
  // signed distance is at least mu: fused, it would be free space.
  return fuses_free_space || z_max + 1e-4 > front;
}

void main() {
  const uint bricks = p.n / SLAMM_BRICK;
  const uint id = slamm_linear_index();
  if (id >= bricks * bricks * bricks) return;
  const uvec3 brick = uvec3(id % bricks, (id / bricks) % bricks, id / (bricks * bricks));
  const bool fuses_free_space = flags[id] != 0u || (p.flags & 4u) != 0u;
  if (!keep(brick, fuses_free_space)) return;
  const uint slot = atomicAdd(list[0], 1u);
  list[4 + slot] = fuses_free_space ? id | SLAMM_BRICK_FUSES_FREE_SPACE : id;
  flags[id] = 0u;
}
