// Push constants of the TSDF shaders (shaders/fusion/*.comp, shaders/raycast/*.comp). Kept
// within 128 bytes, lavapipe's maxPushConstantsSize.
#ifndef SLAMM_TSDF_PUSH_H
#define SLAMM_TSDF_PUSH_H

#include "slamm_shared.h"

SLAMM_GPU_BEGIN

// One volume seen by one camera: what fusion and ray casting both need. The inverse transform
// is formed in the shader (R^T, -R^T t) rather than pushed, to stay within 128 bytes.
struct TsdfViewPush {
  vec4 camera_from_volume[3];  // rows of the 3x4 rigid transform: volume frame (metres) -> camera
  vec4 intrinsics;             // fx, fy, cx, cy
  uvec2 image_size;            // width, height
  uvec2 voxels;                // device address of the voxel buffer (low, high)
  uint n;                      // voxels per side
  float voxel_size;            // metres
  float truncation;            // mu, metres
  float max_weight;            // W_max (fusion); unused by ray casting
  float near_plane;            // metres: readings and rays start here
  float far_plane;             // metres
  uint reserved;               // keeps the struct a multiple of 16 bytes
  uint flags;                  // fusion: bit 0, a mask image restricts the pixels; bit 1, heal; bit 2, fuse free space in every brick (integrate.comp)
};
SLAMM_CHECK_OFFSET(TsdfViewPush, camera_from_volume, 0);
SLAMM_CHECK_OFFSET(TsdfViewPush, intrinsics, 48);
SLAMM_CHECK_OFFSET(TsdfViewPush, image_size, 64);
SLAMM_CHECK_OFFSET(TsdfViewPush, voxels, 72);
SLAMM_CHECK_OFFSET(TsdfViewPush, n, 80);
SLAMM_CHECK_OFFSET(TsdfViewPush, voxel_size, 84);
SLAMM_CHECK_OFFSET(TsdfViewPush, truncation, 88);
SLAMM_CHECK_OFFSET(TsdfViewPush, max_weight, 92);
SLAMM_CHECK_OFFSET(TsdfViewPush, near_plane, 96);
SLAMM_CHECK_OFFSET(TsdfViewPush, far_plane, 100);
SLAMM_CHECK_OFFSET(TsdfViewPush, reserved, 104);
SLAMM_CHECK_OFFSET(TsdfViewPush, flags, 108);
SLAMM_CHECK_SIZE(TsdfViewPush, 112);

// Bricks of 8^3 voxels: the unit of culling and of memory layout (voxels of one brick are
// contiguous, so a brick's workgroup touches one 4 KiB block).
#define SLAMM_BRICK 8
#define SLAMM_BRICK_VOXELS 512
// Bricks per side of a region: ray casting leaps over regions (32^3 voxels) with no surface
// in one step. Region flags follow the brick flags in the same buffer (see TsdfVolume).
#define SLAMM_REGION_BRICKS 4
// Fusion measures the signed distance along the pixel's normal (eta scaled by |n . ray|), so
// surfaces seen at grazing angles keep a full truncation band; the scale stops at this cosine,
// so the band behind a surface reaches at most mu / SLAMM_MIN_SDF_COS along the ray.
#define SLAMM_MIN_SDF_COS 0.2
// Set on a culled brick's id in the brick list when fusion updates the free space in it: the
// brick held a surface before the frame, or the volume fuses free space everywhere (flags bit
// 2; integrate.comp).
#define SLAMM_BRICK_FUSES_FREE_SPACE 0x80000000u
// Depth tiles of 8x8 pixels summarise a frame for brick culling: the smaller the tile, the
// tighter its depth bounds (16x16 kept 9 % more bricks on 7-Scenes), but a brick reads every
// tile it covers, and one covering more than 256 is kept unread (4x4 tiles kept more again).
#define SLAMM_DEPTH_TILE 8
// +inf as float bits, what the host clears a minimum of non-negative float bits (atomicMin in
// a shader) to: ray_ranges.comp's nears, depth_tiles.comp's frame front.
#define SLAMM_POSITIVE_INFINITY_BITS 0x7f800000u
// Ray casting starts and stops each tile of 8x8 rays within the depths of the surface bricks
// that cover it (shaders/raycast/ray_ranges.comp).
#define SLAMM_RAY_TILE 8

SLAMM_GPU_END

#endif  // SLAMM_TSDF_PUSH_H
