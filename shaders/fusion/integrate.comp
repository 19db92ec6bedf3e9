#version 460
// F, TSDF fusion (KinectFusion; DESIGN.md section 5): one 8x8 workgroup per brick kept by
// cull_bricks, each invocation a column of the brick's voxels. For each voxel centre p:
// p_c = T_cv p; if z > 0 and p_c projects (nearest pixel) onto a valid depth: d is read at the
// exact sub-pixel projection, interpolating inverse depth bilinearly over the four pixels around
// it (exact for planes: 1/z is affine in the image) when all four are valid and agree within mu,
// else the nearest pixel's depth. Nearest-pixel depth alone puts +-half a pixel of depth change
// into eta, which on floors seen at grazing angles is centimetres and fuses as a staircase that
// biases tracking. eta = d - z, and the signed distance is its component along the pixel's
// normal n (live normal map, facing the camera): sdf = eta * max(|n . p_c / z|,
// SLAMM_MIN_SDF_COS), or eta where n is invalid. With the plain eta a floor seen at a grazing
// angle alpha gets a band only mu * sin(alpha) thick, which misses most voxel centres, so the
// floor never gets a zero crossing and tracking loses the constraint it gives.
// If sdf >= -mu: f = min(1, sdf/mu),
// F' = (F W + f) / (W + 1), W' = min(W + 1, W_max); colour is averaged only where |sdf| < mu,
// with its own weight. Free space (f = 1) is fused only in bricks that held a surface before the
// frame (flag set; SLAMM_BRICK_FUSES_FREE_SPACE in the brick list), as voxel hashing allocates
// only blocks in the band: it carves away a surface that is no longer there, and elsewhere it
// would only count how often empty space was seen empty. Unobserved voxels read as free space
// anyway. This lets culling drop the bricks in front of the band, most of the view frustum. With
// flags bit 2 free space is fused everywhere (KinectFusion): objects' models, where a weight of
// free space seen around the object keeps a frame fused a little off from growing a copy.
// With flags bit 0 set, only pixels whose mask is non-zero contribute.
// With bit 1 too (healing S_0 after something moved), a mask value of 2 marks a pixel where the
// scene changed: the voxels it updates forget what they held (W = 0, colour weight 0) and take
// this frame's measurement, so the surface an object left is gone in one frame rather than
// after W_max frames of averaging against it.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_ballot : require
#extension GL_EXT_control_flow_attributes : require
#include "slamm_workgroup.glsl"
#include "tsdf_voxel.glsl"

layout(push_constant) uniform PushBlock { TsdfViewPush p; };
// The per-pixel inputs and the voxels are read as texel buffers (engine/texel_view.h says why).
layout(binding = 0, r32f) uniform readonly imageBuffer depth_texels;
layout(binding = 1, r32ui) uniform readonly uimageBuffer rgba_texels;
layout(binding = 2, r32ui) uniform readonly uimageBuffer mask_texels;
layout(std430, binding = 3) readonly buffer List { uint list[]; };
layout(binding = 4, rgba32f) uniform readonly imageBuffer normal_texels;
// Brick flags, then region flags (TsdfVolume): cull_bricks cleared the kept bricks' flags, and
// every voxel that holds a surface after this frame (observed, tsdf < 1) sets its brick's and
// region's. Doing it here, rather than in a pass of its own with a workgroup reduction, saves
// a dispatch over the kept bricks and two barriers, which on lavapipe cost a third as much as
// the fusion itself.
layout(std430, binding = 5) buffer Flags { uint flags[]; };
// The volume's tsdf words and colour words (tsdf_voxel.glsl), read here; written through the
// device address.
layout(binding = 6, r32ui) uniform readonly uimageBuffer tsdf_texels;
layout(binding = 7, r32ui) uniform readonly uimageBuffer colour_texels;

float depth_px(uint i) { return imageLoad(depth_texels, int(i)).x; }

// Depth at sub-pixel uv (pixel centres at integer coordinates), see the header comment.
float depth_at(vec2 uv, float nearest) {
  const ivec2 b = ivec2(floor(uv));
  if (b.x < 0 || b.y < 0 || b.x + 1 >= int(p.image_size.x) || b.y + 1 >= int(p.image_size.y)) return nearest;
  const uint i = uint(b.y) * p.image_size.x + uint(b.x);
  const vec4 d = vec4(depth_px(i), depth_px(i + 1), depth_px(i + p.image_size.x), depth_px(i + p.image_size.x + 1));
  const float lo = min(min(d.x, d.y), min(d.z, d.w)), hi = max(max(d.x, d.y), max(d.z, d.w));
  if (lo <= 0.0 || hi - lo >= p.truncation) return nearest;
  const vec2 f = uv - vec2(b);
  const vec4 inv = 1.0 / d;
  return 1.0 / mix(mix(inv.x, inv.y, f.x), mix(inv.z, inv.w, f.x), f.y);
}

// The voxel at c after this frame (unchanged where the frame does not update it).
uvec2 fused(ivec3 c, uvec2 voxel, bool fuses_free_space) {
  const vec3 pc = transform_point(p.camera_from_volume, (vec3(c) + 0.5) * p.voxel_size);
  if (pc.z <= 0.0) return voxel;
  const vec2 uv = vec2(p.intrinsics.x * pc.x / pc.z + p.intrinsics.z, p.intrinsics.y * pc.y / pc.z + p.intrinsics.w);
  const int px = int(floor(uv.x + 0.5));
  const int py = int(floor(uv.y + 0.5));
  if (px < 0 || py < 0 || px >= int(p.image_size.x) || py >= int(p.image_size.y)) return voxel;
  const uint pixel = uint(py) * p.image_size.x + uint(px);
  const float nearest = depth_px(pixel);
  if (nearest <= 0.0) return voxel;
  const uint m = (p.flags & 1u) != 0u ? imageLoad(mask_texels, int(pixel)).x : 1u;
  if (m == 0u) return voxel;
  const bool forget = (p.flags & 2u) != 0u && m == 2u;
  const vec4 n = imageLoad(normal_texels, int(pixel));
  const float along_normal = n.w > 0.0 ? max(abs(dot(n.xyz, pc / pc.z)), SLAMM_MIN_SDF_COS) : 1.0;
  // depth_at stays within mu of the nearest pixel's depth (it blends only pixels that agree
  // within mu). Where even that bound leaves the voxel a band in front of the surface it is free
  // space whatever the blend, and its four reads are saved: most voxels of the kept bricks.
  const bool in_front = (nearest - p.truncation - pc.z) * along_normal >= p.truncation;
  if (in_front && !fuses_free_space) return voxel;
  float d = nearest;
  if (!in_front) d = depth_at(uv, nearest);
  const float sdf = (d - pc.z) * along_normal;
  if (sdf < -p.truncation) return voxel;
  const float f = min(1.0, sdf / p.truncation);
  if (f >= 1.0 && !fuses_free_space) return voxel;

  const vec2 fw = unpackHalf2x16(voxel.x);
  const float w = forget ? 0.0 : fw.y;
  voxel.x = packHalf2x16(vec2((fw.x * w + f) / (w + 1.0), min(w + 1.0, p.max_weight)));
  if (abs(sdf) < p.truncation) {
    // Colour of the surface point nearest the voxel (p_c - sdf n), not of the pixel the voxel
    // centre projects to: that one lies sdf * tan(view angle) to the side, so voxels off the
    // surface would take colours that shift with the viewing direction, and E's photometric
    // term would follow them.
    uint colour_pixel = pixel;
    if (n.w > 0.0) {
      const vec3 ps = pc - sdf * n.xyz;
      const int sx = int(floor(p.intrinsics.x * ps.x / ps.z + p.intrinsics.z + 0.5));
      const int sy = int(floor(p.intrinsics.y * ps.y / ps.z + p.intrinsics.w + 0.5));
      if (ps.z > 0.0 && sx >= 0 && sy >= 0 && sx < int(p.image_size.x) && sy < int(p.image_size.y)) {
        colour_pixel = uint(sy) * p.image_size.x + uint(sx);
      }
    }
    const vec4 old = unpackUnorm4x8(voxel.y);
    const float cw = forget ? 0.0 : round(old.w * 255.0);
    const vec3 colour = (old.rgb * cw + unpackUnorm4x8(imageLoad(rgba_texels, int(colour_pixel)).x).rgb) / (cw + 1.0);
    voxel.y = packUnorm4x8(vec4(colour, min(cw + 1.0, 255.0) / 255.0));
  }
  return voxel;
}

void main() {
  // The brick is the workgroup's: one lane reads the list and broadcasts it (each load costs
  // every lane that runs it tens of cycles on lavapipe).
  const uint group = gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x;
  uvec2 listed = uvec2(0u);
  if (subgroupElect()) {
    listed.x = list[0];
    if (group < listed.x) listed.y = list[4 + group];
  }
  listed = subgroupBroadcastFirst(listed);
  if (group >= listed.x) return;
  const uint entry = listed.y;
  const uint id = entry & ~SLAMM_BRICK_FUSES_FREE_SPACE;
  const bool fuses_free_space = (entry & SLAMM_BRICK_FUSES_FREE_SPACE) != 0u;
  const uint bricks = p.n / SLAMM_BRICK;
  const uvec3 brick = uvec3(id % bricks, (id / bricks) % bricks, id / (bricks * bricks));
  Voxels volume = Voxels(p.voxels);
  // An 8x8 workgroup, each invocation fusing the brick's column of 8 voxels along z: lavapipe
  // spends more on starting an invocation of this kernel than on most voxels' fusion, and with
  // one voxel per invocation that overhead was a fifth of F's time (bench integrate_256, both
  // ways in one process: 59 against 75 ms). The loop is unrolled: as a loop it was slower still.
  const uvec3 column = brick * SLAMM_BRICK + uvec3(gl_LocalInvocationID.xy, 0u);
  bool surface = false;
  [[unroll]] for (uint z = 0u; z < SLAMM_BRICK; ++z) {
    const ivec3 c = ivec3(column + uvec3(0u, 0u, z));
    const uint index = voxel_index(c, p.n);
    const uvec2 before = uvec2(imageLoad(tsdf_texels, int(index)).x, imageLoad(colour_texels, int(index)).x);
    const uvec2 after = fused(c, before, fuses_free_space);
    if (after.x != before.x) volume.v[index] = after.x;
    if (after.y != before.y) volume.v[colour_word(index, p.n)] = after.y;
    const vec2 fw = unpackHalf2x16(after.x);
    surface = surface || (fw.y > 0.0 && fw.x < 1.0);
  }
  if (surface) {
    const uint regions = (bricks + SLAMM_REGION_BRICKS - 1u) / SLAMM_REGION_BRICKS;
    const uvec3 r = brick / SLAMM_REGION_BRICKS;
    flags[id] = 1u;
    flags[bricks * bricks * bricks + (r.z * regions + r.y) * regions + r.x] = 1u;
  }
}
