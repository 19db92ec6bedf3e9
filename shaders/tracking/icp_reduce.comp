#version 460
// E, one Gauss-Newton step of ICP+RGB frame-to-model tracking (DESIGN.md section 5): for each
// live pixel with a vertex, q = T p_l is projected into the reference (the ray cast of the
// model); the pair (projective association) is kept when |q - p_r| < max_distance and the
// normals agree within the angle. Residuals: point-to-plane r_g = n_r . (q - p_r) and
// photometric r_p = I_r(pi(q)) - I_l(u) (bilinear), each scaled and Huber-weighted. Jacobians
// for T <- exp(xi) T, xi = (v, w): J_g = [n_r, q x n_r], J_p = [g, q x g] with
// g = J_pi(q)^T grad I_r. A fixed number of 1-D workgroups strides over the image (each
// invocation accumulates many pixels in registers, so the workgroup's reduction runs once per
// workgroup, not per 128 pixels); each workgroup writes one row of partial sums, which the host
// adds in double. The workgroup's reduction adds each subgroup's terms first (subgroupAdd, in
// registers), then, after its one barrier, the subgroups' sums. A tree over shared memory took
// seven barriers (coroutine switches on lavapipe), about half of a level-0 iteration there; with
// this a level-0 iteration takes 0.57-0.59 of the time it took with the tree (slamm bench, one
// 7-Scenes frame, both kernels alternating in one process). It works for any subgroup size, so
// there is no fallback path. It adds in another order than the tree did, and the default run's
// regrasp of the figure, which holds or slips by luck (README), slips with it.
#extension GL_GOOGLE_include_directive : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "slamm_workgroup.glsl"
#include "icp_push.h"
#include "tsdf_voxel.glsl"

layout(push_constant) uniform PushBlock { IcpPush p; };
// The maps are read as texel buffers (engine/texel_view.h says why).
layout(binding = 0, rgba32f) uniform readonly imageBuffer live_vertex;
layout(binding = 1, rgba32f) uniform readonly imageBuffer live_normal;
layout(binding = 2, r32f) uniform readonly imageBuffer live_intensity;
layout(binding = 3, rgba32f) uniform readonly imageBuffer ref_vertex;
layout(binding = 4, rgba32f) uniform readonly imageBuffer ref_normal;
// The reference intensity with -1 where the reference holds no surface (icp_mark_reference.comp).
layout(binding = 5, r32f) uniform readonly imageBuffer ref_intensity_texels;
layout(std430, binding = 6) writeonly buffer Partials { float partials[]; };

// One sum per subgroup and term: a slot per invocation, for subgroups of any size.
shared float sums[SLAMM_ICP_TERMS][kLocalX];

float ref_intensity(uint i) { return imageLoad(ref_intensity_texels, int(i)).x; }

float huber_weight(float r) {
  const float a = abs(r);
  return a <= p.huber ? 1.0 : p.huber / a;
}

float bilinear(float top_left, float top_right, float bottom_left, float bottom_right, vec2 f) {
  return mix(mix(top_left, top_right, f.x), mix(bottom_left, bottom_right, f.x), f.y);
}

// The reference intensity bilinear at uv and its central differences one pixel either way in
// x and y (the sums of the photometric term). Those five samples cover 12 pixels, read once here
// (five separate bilinear reads would load 20); false unless all 12 are inside the image and
// hold a surface (marked intensity >= 0), as each of the five needs its four.
bool sample_ref_cross(vec2 uv, out float centre, out vec2 difference) {
  const ivec2 b = ivec2(floor(uv));
  if (b.x < 1 || b.y < 1 || b.x + 2 >= int(p.size.x) || b.y + 2 >= int(p.size.y)) return false;
  const uint w = p.size.x;
  // Row starts: (x, y-1), (x-1, y), (x-1, y+1), (x, y+2) for the pixel b = (x, y).
  const uint r0 = uint(b.y - 1) * w + uint(b.x), r1 = r0 + w - 1u, r2 = r1 + w, r3 = r2 + w + 1u;
  const vec2 top = vec2(ref_intensity(r0), ref_intensity(r0 + 1u));
  const vec4 upper = vec4(ref_intensity(r1), ref_intensity(r1 + 1u), ref_intensity(r1 + 2u), ref_intensity(r1 + 3u));
  const vec4 lower = vec4(ref_intensity(r2), ref_intensity(r2 + 1u), ref_intensity(r2 + 2u), ref_intensity(r2 + 3u));
  const vec2 bottom = vec2(ref_intensity(r3), ref_intensity(r3 + 1u));
  if (any(lessThan(upper, vec4(0.0))) || any(lessThan(lower, vec4(0.0))) ||
      any(lessThan(vec4(top, bottom), vec4(0.0)))) {
    return false;
  }
  const vec2 f = uv - vec2(b);
  centre = bilinear(upper.y, upper.z, lower.y, lower.z, f);
  difference = vec2(bilinear(upper.z, upper.w, lower.z, lower.w, f) - bilinear(upper.x, upper.y, lower.x, lower.y, f),
                    bilinear(lower.y, lower.z, bottom.x, bottom.y, f) - bilinear(top.x, top.y, upper.y, upper.z, f));
  return true;
}

// The 29 partial sums in named vectors with constant indices: a float[29] indexed in a loop
// became per-lane scratch memory on lavapipe and cost more than half of the whole reduction.
// Layout (SLAMM_ICP_TERMS): J^T W J upper triangle row by row (0-20), J^T W r (21-26), the
// weighted squared error (27), the inlier count (28).
struct Sums {
  vec4 s0, s1, s2, s3, s4, s5, s6;
  float count;
};

// One residual r with weight w and Jacobian (jv, jw) (translation, rotation parts).
void accumulate(inout Sums t, vec3 jv, vec3 jw, float r, float w) {
  const vec3 wv = w * jv, ww = w * jw;
  t.s0 += wv.x * vec4(jv, jw.x);                                      // (0,0) (0,1) (0,2) (0,3)
  t.s1 += vec4(wv.x * jw.y, wv.x * jw.z, wv.y * jv.y, wv.y * jv.z);   // (0,4) (0,5) (1,1) (1,2)
  t.s2 += vec4(wv.y * jw, wv.z * jv.z);                               // (1,3) (1,4) (1,5) (2,2)
  t.s3 += vec4(wv.z * jw, ww.x * jw.x);                               // (2,3) (2,4) (2,5) (3,3)
  t.s4 += vec4(ww.x * jw.y, ww.x * jw.z, ww.y * jw.y, ww.y * jw.z);   // (3,4) (3,5) (4,4) (4,5)
  t.s5 += vec4(ww.z * jw.z, wv * r);                                  // (5,5) J^T r 0-2
  t.s6 += vec4(ww * r, w * r * r);                                    // J^T r 3-5, error
}

void main() {
  Sums t = Sums(vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0), 0.0);

  const uint stride = gl_NumWorkGroups.x * kLocalX;
  for (uint i = gl_GlobalInvocationID.x; i < p.size.x * p.size.y; i += stride) {
    const vec4 pl = imageLoad(live_vertex, int(i));
    const vec4 nl = imageLoad(live_normal, int(i));
    if (pl.w > 0.0 && nl.w > 0.0) {
      const vec3 q = transform_point(p.ref_from_live, pl.xyz);
      if (q.z > 0.0) {
        const vec2 uv = vec2(p.intrinsics.x * q.x / q.z + p.intrinsics.z, p.intrinsics.y * q.y / q.z + p.intrinsics.w);
        const ivec2 ur = ivec2(floor(uv + 0.5));
        if (ur.x >= 0 && ur.y >= 0 && ur.x < int(p.size.x) && ur.y < int(p.size.y)) {
          const uint ri = uint(ur.y) * p.size.x + uint(ur.x);
          const vec4 pr = imageLoad(ref_vertex, int(ri));
          const vec4 nr = imageLoad(ref_normal, int(ri));
          const vec3 nq = rotate_vector(p.ref_from_live, nl.xyz);
          if (pr.w > 0.0 && nr.w > 0.0 && distance(q, pr.xyz) < p.max_distance &&
              dot(nq, nr.xyz) >= p.min_normal_cos) {
            // Point-to-plane.
            const float rg = p.geometric_scale * dot(nr.xyz, q - pr.xyz);
            accumulate(t, p.geometric_scale * nr.xyz, p.geometric_scale * cross(q, nr.xyz), rg, huber_weight(rg));
            t.count += 1.0;
            // Photometric, where the reference has a surface around pi(q).
            float i0;
            vec2 difference;
            if (p.photometric_scale > 0.0 && sample_ref_cross(uv, i0, difference)) {
              const float rp = p.photometric_scale * (i0 - imageLoad(live_intensity, int(i)).x);
              const vec2 grad = 0.5 * p.photometric_scale * difference;
              const float iz = 1.0 / q.z;
              const vec3 g = vec3(grad.x * p.intrinsics.x * iz, grad.y * p.intrinsics.y * iz,
                                  -(grad.x * p.intrinsics.x * q.x + grad.y * p.intrinsics.y * q.y) * iz * iz);
              accumulate(t, g, cross(q, g), rp, huber_weight(rp));
            }
          }
        }
      }
    }
  }

  // The subgroup's sums, stored by one of its invocations; then the first subgroup adds them.
  const vec4 rows[7] = vec4[7](t.s0, t.s1, t.s2, t.s3, t.s4, t.s5, t.s6);
  for (int v = 0; v < 7; ++v) {
    const vec4 r = subgroupAdd(rows[v]);
    if (subgroupElect()) {
      for (int c = 0; c < 4; ++c) sums[4 * v + c][gl_SubgroupID] = r[c];
    }
  }
  const float count = subgroupAdd(t.count);
  if (subgroupElect()) sums[28][gl_SubgroupID] = count;
  barrier();
  if (gl_SubgroupID != 0u) return;
  for (int k = 0; k < SLAMM_ICP_TERMS; ++k) {
    float x = 0.0;
    for (uint j = gl_SubgroupInvocationID; j < gl_NumSubgroups; j += gl_SubgroupSize) x += sums[k][j];
    const float r = subgroupAdd(x);
    if (subgroupElect()) partials[gl_WorkGroupID.x * SLAMM_ICP_TERMS + k] = r;
  }
}
