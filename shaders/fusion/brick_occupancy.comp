#version 460
// After fusion, for every brick the frame touched (the culled list), whether it holds a
// surface: any observed voxel with tsdf < 1, and then its region holds one too. Ray casting
// leaps over bricks and regions without one.
#extension GL_GOOGLE_include_directive : require
#include "slamm_workgroup.glsl"
#include "tsdf_voxel.glsl"

layout(push_constant) uniform PushBlock { TsdfViewPush p; };
layout(std430, binding = 0) readonly buffer List { uint list[]; };
layout(std430, binding = 1) writeonly buffer Flags { uint flags[]; };

shared uint occupied;

void main() {
  const uint group = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  if (group >= list[0]) return;  // uniform across the workgroup
  const uint id = list[4 + group];
  if (gl_LocalInvocationIndex == 0) occupied = 0u;
  barrier();
  Voxels volume = Voxels(p.voxels);
  const uvec2 voxel = volume.v[id * SLAMM_BRICK_VOXELS + gl_LocalInvocationIndex];
  const vec2 fw = unpackHalf2x16(voxel.x);
  if (fw.y > 0.0 && fw.x < 1.0) atomicOr(occupied, 1u);
  barrier();
  if (gl_LocalInvocationIndex == 0) {
    flags[id] = occupied;
    if (occupied != 0u) {
      // The region flag after the brick flags (TsdfVolume): set, never cleared here.
      const uint bricks = p.n / SLAMM_BRICK;
      const uint regions = (bricks + SLAMM_REGION_BRICKS - 1u) / SLAMM_REGION_BRICKS;
      const uvec3 b = uvec3(id % bricks, (id / bricks) % bricks, id / (bricks * bricks)) / SLAMM_REGION_BRICKS;
      flags[bricks * bricks * bricks + (b.z * regions + b.y) * regions + b.x] = 1u;
    }
  }
}
