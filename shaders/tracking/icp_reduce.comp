#version 460
// E, one Gauss-Newton step of ICP+RGB frame-to-model tracking (DESIGN.md section 5): for each
// live pixel with a vertex, q = T p_l is projected into the reference (the ray cast of the
// model); the pair (projective association) is kept when |q - p_r| < max_distance and the
// normals agree within the angle. Residuals: point-to-plane r_g = n_r . (q - p_r) and
// photometric r_p = I_r(pi(q)) - I_l(u) (bilinear), each scaled and Huber-weighted. Jacobians
// for T <- exp(xi) T, xi = (v, w): J_g = [n_r, q x n_r], J_p = [g, q x g] with
// g = J_pi(q)^T grad I_r. A fixed number of 1-D workgroups strides over the image (each
// invocation accumulates many pixels in registers, so the shared-memory reduction - costly on
// lavapipe, where barriers are coroutine switches - runs once per workgroup, not per 128
// pixels); each workgroup writes one row of partial sums, which the host adds in double.
#extension GL_GOOGLE_include_directive : require
#include "slamm_workgroup.glsl"
#include "icp_push.h"
#include "tsdf_voxel.glsl"

layout(push_constant) uniform PushBlock { IcpPush p; };
layout(std430, binding = 0) readonly buffer LiveVertex { vec4 live_vertex[]; };
layout(std430, binding = 1) readonly buffer LiveNormal { vec4 live_normal[]; };
layout(std430, binding = 2) readonly buffer LiveIntensity { float live_intensity[]; };
layout(std430, binding = 3) readonly buffer RefVertex { vec4 ref_vertex[]; };
layout(std430, binding = 4) readonly buffer RefNormal { vec4 ref_normal[]; };
layout(std430, binding = 5) readonly buffer RefIntensity { float ref_intensity[]; };
layout(std430, binding = 6) writeonly buffer Partials { float partials[]; };

// Workgroups are at most 256 invocations (the host uses 16 x 8).
shared float sums[SLAMM_ICP_TERMS][256];

float huber_weight(float r) {
  const float a = abs(r);
  return a <= p.huber ? 1.0 : p.huber / a;
}

// Reference intensity at a sub-pixel position, bilinear over four valid pixels; false when any
// of them has no model surface.
bool sample_ref(vec2 uv, out float value) {
  const ivec2 base = ivec2(floor(uv));
  if (base.x < 0 || base.y < 0 || base.x + 1 >= int(p.size.x) || base.y + 1 >= int(p.size.y)) return false;
  const vec2 f = uv - vec2(base);
  const uint i = uint(base.y) * p.size.x + uint(base.x);
  if (ref_vertex[i].w == 0.0 || ref_vertex[i + 1].w == 0.0 || ref_vertex[i + p.size.x].w == 0.0 ||
      ref_vertex[i + p.size.x + 1].w == 0.0) {
    return false;
  }
  value = mix(mix(ref_intensity[i], ref_intensity[i + 1], f.x),
              mix(ref_intensity[i + p.size.x], ref_intensity[i + p.size.x + 1], f.x), f.y);
  return true;
}

void accumulate(inout float terms[SLAMM_ICP_TERMS], float j[6], float r, float w) {
  int k = 0;
  for (int a = 0; a < 6; ++a) {
    for (int b = a; b < 6; ++b) terms[k++] += w * j[a] * j[b];
  }
  for (int a = 0; a < 6; ++a) terms[21 + a] += w * j[a] * r;
  terms[27] += w * r * r;
}

void main() {
  float terms[SLAMM_ICP_TERMS];
  for (int k = 0; k < SLAMM_ICP_TERMS; ++k) terms[k] = 0.0;

  const uint stride = gl_NumWorkGroups.x * kLocalX;
  for (uint i = gl_GlobalInvocationID.x; i < p.size.x * p.size.y; i += stride) {
    const vec4 pl = live_vertex[i];
    const vec4 nl = live_normal[i];
    if (pl.w > 0.0 && nl.w > 0.0) {
      const vec3 q = transform_point(p.ref_from_live, pl.xyz);
      if (q.z > 0.0) {
        const vec2 uv = vec2(p.intrinsics.x * q.x / q.z + p.intrinsics.z, p.intrinsics.y * q.y / q.z + p.intrinsics.w);
        const ivec2 ur = ivec2(floor(uv + 0.5));
        if (ur.x >= 0 && ur.y >= 0 && ur.x < int(p.size.x) && ur.y < int(p.size.y)) {
          const uint ri = uint(ur.y) * p.size.x + uint(ur.x);
          const vec4 pr = ref_vertex[ri];
          const vec4 nr = ref_normal[ri];
          const vec3 nq = rotate_vector(p.ref_from_live, nl.xyz);
          if (pr.w > 0.0 && nr.w > 0.0 && distance(q, pr.xyz) < p.max_distance &&
              dot(nq, nr.xyz) >= p.min_normal_cos) {
            // Point-to-plane.
            const float rg = p.geometric_scale * dot(nr.xyz, q - pr.xyz);
            const vec3 jn = p.geometric_scale * nr.xyz, jw = p.geometric_scale * cross(q, nr.xyz);
            float jg[6] = float[6](jn.x, jn.y, jn.z, jw.x, jw.y, jw.z);
            accumulate(terms, jg, rg, huber_weight(rg));
            terms[28] += 1.0;
            // Photometric, where the reference has a surface around pi(q).
            float i0, ix0, ix1, iy0, iy1;
            if (p.photometric_scale > 0.0 && sample_ref(uv, i0) && sample_ref(uv - vec2(1, 0), ix0) &&
                sample_ref(uv + vec2(1, 0), ix1) && sample_ref(uv - vec2(0, 1), iy0) && sample_ref(uv + vec2(0, 1), iy1)) {
              const float rp = p.photometric_scale * (i0 - live_intensity[i]);
              const vec2 grad = 0.5 * p.photometric_scale * vec2(ix1 - ix0, iy1 - iy0);
              const float iz = 1.0 / q.z;
              const vec3 g = vec3(grad.x * p.intrinsics.x * iz, grad.y * p.intrinsics.y * iz,
                                  -(grad.x * p.intrinsics.x * q.x + grad.y * p.intrinsics.y * q.y) * iz * iz);
              const vec3 gw = cross(q, g);
              float jp[6] = float[6](g.x, g.y, g.z, gw.x, gw.y, gw.z);
              accumulate(terms, jp, rp, huber_weight(rp));
            }
          }
        }
      }
    }
  }

  // Tree reduction of the workgroup's terms in shared memory.
  const uint lid = gl_LocalInvocationIndex;
  const uint count = kLocalX;
  for (int k = 0; k < SLAMM_ICP_TERMS; ++k) sums[k][lid] = terms[k];
  barrier();
  for (uint half_width = count / 2; half_width > 0; half_width /= 2) {
    if (lid < half_width) {
      for (int k = 0; k < SLAMM_ICP_TERMS; ++k) sums[k][lid] += sums[k][lid + half_width];
    }
    barrier();
  }
  if (lid < SLAMM_ICP_TERMS) {
    partials[gl_WorkGroupID.x * SLAMM_ICP_TERMS + lid] = sums[lid][0];
  }
}
