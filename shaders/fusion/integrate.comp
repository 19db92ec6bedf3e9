#version 460
// F, TSDF fusion (KinectFusion; DESIGN.md section 5): one 8x8x8 workgroup per brick kept by
// cull_bricks. For each voxel centre p: p_c = T_cv p; if z > 0 and p_c projects (nearest
// pixel) onto a valid depth d: eta = d - z; if eta >= -mu: f = min(1, eta/mu),
// F' = (F W + f) / (W + 1), W' = min(W + 1, W_max); colour is averaged only where |eta| < mu,
// with its own weight. With flags bit 0 set, only pixels whose mask is non-zero contribute.
#extension GL_GOOGLE_include_directive : require
#include "slamm_workgroup.glsl"
#include "tsdf_voxel.glsl"

layout(push_constant) uniform PushBlock { TsdfViewPush p; };
layout(std430, binding = 0) readonly buffer Depth { float depth[]; };
layout(std430, binding = 1) readonly buffer Colour { uint rgba[]; };
layout(std430, binding = 2) readonly buffer Mask { uint mask[]; };
layout(std430, binding = 3) readonly buffer List { uint list[]; };

void main() {
  const uint group = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  if (group >= list[0]) return;
  const uint id = list[4 + group];
  const uint bricks = p.n / SLAMM_BRICK;
  const uvec3 brick = uvec3(id % bricks, (id / bricks) % bricks, id / (bricks * bricks));
  const ivec3 c = ivec3(brick * SLAMM_BRICK + gl_LocalInvocationID);

  const vec3 pc = transform_point(p.camera_from_volume, (vec3(c) + 0.5) * p.voxel_size);
  if (pc.z <= 0.0) return;
  const int px = int(floor(p.intrinsics.x * pc.x / pc.z + p.intrinsics.z + 0.5));
  const int py = int(floor(p.intrinsics.y * pc.y / pc.z + p.intrinsics.w + 0.5));
  if (px < 0 || py < 0 || px >= int(p.image_size.x) || py >= int(p.image_size.y)) return;
  const uint pixel = uint(py) * p.image_size.x + uint(px);
  const float d = depth[pixel];
  if (d <= 0.0) return;
  if ((p.flags & 1u) != 0u && mask[pixel] == 0u) return;
  const float eta = d - pc.z;
  if (eta < -p.truncation) return;

  Voxels volume = Voxels(p.voxels);
  const uint index = voxel_index(c, p.n);
  uvec2 voxel = volume.v[index];
  const vec2 fw = unpackHalf2x16(voxel.x);
  const float f = min(1.0, eta / p.truncation);
  const float w = fw.y;
  voxel.x = packHalf2x16(vec2((fw.x * w + f) / (w + 1.0), min(w + 1.0, p.max_weight)));
  if (abs(eta) < p.truncation) {
    const vec4 old = unpackUnorm4x8(voxel.y);
    const float cw = round(old.w * 255.0);
    const vec3 colour = (old.rgb * cw + unpackUnorm4x8(rgba[pixel]).rgb) / (cw + 1.0);
    voxel.y = packUnorm4x8(vec4(colour, min(cw + 1.0, 255.0) / 255.0));
  }
  volume.v[index] = voxel;
}
