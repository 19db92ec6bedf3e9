// Ray / primitive intersection in the primitive's frame (shaders/include/sim_render.h kinds).
// The ray is o + s u with u a unit vector; a hit returns the entry distance s > 0 and the
// outward unit normal there. A primitive that contains the ray's origin is never hit: a camera
// inside a solid (e.g. inside the head's collision box) sees through it rather than going black.
// host/sim/render_reference.cpp is the double-precision reference of the same tests.
#ifndef SLAMM_SIM_INTERSECT_GLSL
#define SLAMM_SIM_INTERSECT_GLSL

#include "sim_render.h"

const float kSimNoHit = 3.0e38;

// Entry of the ray into the sphere of radius r at c. Solved from the point of closest approach
// rather than the textbook quadratic, so that a small sphere far away keeps its precision.
float sim_sphere_entry(vec3 o, vec3 u, vec3 c, float r) {
  const vec3 oc = o - c;
  const float s_mid = -dot(oc, u);
  const vec3 q = oc + s_mid * u;
  const float h2 = r * r - dot(q, q);
  if (h2 < 0.0) return kSimNoHit;
  const float s = s_mid - sqrt(h2);
  return s > 0.0 ? s : kSimNoHit;
}

// Entry into the infinite cylinder x^2 + y^2 = r^2, accepted only where |z| <= h.
float sim_tube_entry(vec3 o, vec3 u, float r, float h) {
  const float a = dot(u.xy, u.xy);
  if (a < 1e-12) return kSimNoHit;  // parallel to the axis: only caps can be hit
  const float s_mid = -dot(o.xy, u.xy) / a;
  const vec2 q = o.xy + s_mid * u.xy;
  const float h2 = (r * r - dot(q, q)) / a;
  if (h2 < 0.0) return kSimNoHit;
  const float s = s_mid - sqrt(h2);
  return (s > 0.0 && abs(o.z + s * u.z) <= h) ? s : kSimNoHit;
}

bool sim_contains(SimPrimitive prim, vec3 o) {
  const vec4 e = prim.size;
  if (prim.kind == SLAMM_SIM_BOX) return all(lessThan(abs(o), e.xyz));
  if (prim.kind == SLAMM_SIM_CYLINDER) return dot(o.xy, o.xy) < e.x * e.x && abs(o.z) < e.y;
  if (prim.kind == SLAMM_SIM_SPHERE) return dot(o, o) < e.x * e.x;
  if (prim.kind == SLAMM_SIM_CAPSULE) {
    const vec3 a = vec3(0.0, 0.0, clamp(o.z, -e.y, e.y));
    return dot(o - a, o - a) < e.x * e.x;
  }
  if (prim.kind == SLAMM_SIM_PLANE) return o.z < 0.0;
  return false;
}

// Entry distance along u (kSimNoHit when missed) and the outward normal at the entry.
float sim_intersect(SimPrimitive prim, vec3 o, vec3 u, out vec3 n) {
  n = vec3(0.0, 0.0, 1.0);
  if (prim.kind == SLAMM_SIM_DECAL || sim_contains(prim, o)) return kSimNoHit;
  const vec4 e = prim.size;
  if (prim.kind == SLAMM_SIM_BOX) {
    // Slab test; components of u that are exactly 0 become tiny so that 1/u stays finite.
    const vec3 safe = mix(u, vec3(1e-30), equal(u, vec3(0.0)));
    const vec3 inv = 1.0 / safe;
    const vec3 a = (-e.xyz - o) * inv, b = (e.xyz - o) * inv;
    const vec3 lo = min(a, b), hi = max(a, b);
    const float enter = max(max(lo.x, lo.y), lo.z);
    const float leave = min(min(hi.x, hi.y), hi.z);
    if (enter > leave || enter <= 0.0) return kSimNoHit;
    const int axis = lo.x == enter ? 0 : (lo.y == enter ? 1 : 2);
    n = vec3(0.0);
    n[axis] = u[axis] > 0.0 ? -1.0 : 1.0;
    return enter;
  }
  if (prim.kind == SLAMM_SIM_SPHERE) {
    const float s = sim_sphere_entry(o, u, vec3(0.0), e.x);
    if (s < kSimNoHit) n = (o + s * u) / e.x;
    return s;
  }
  if (prim.kind == SLAMM_SIM_PLANE) {
    if (u.z >= 0.0) return kSimNoHit;
    n = vec3(0.0, 0.0, 1.0);
    return -o.z / u.z;
  }
  // Cylinder and capsule: the side first, then the caps (flat discs or hemispheres). The
  // solids are convex and the origin is outside, so the nearest entry of the pieces is the hit.
  float best = sim_tube_entry(o, u, e.x, e.y);
  if (best < kSimNoHit) {
    const vec3 p = o + best * u;
    n = vec3(p.xy / e.x, 0.0);
  }
  if (prim.kind == SLAMM_SIM_CYLINDER) {
    if (abs(u.z) > 1e-12) {
      for (int k = 0; k < 2; ++k) {
        const float z = k == 0 ? e.y : -e.y;
        const float s = (z - o.z) / u.z;
        const vec3 p = o + s * u;
        if (s > 0.0 && s < best && dot(p.xy, p.xy) <= e.x * e.x) {
          best = s;
          n = vec3(0.0, 0.0, k == 0 ? 1.0 : -1.0);
        }
      }
    }
  } else {
    for (int k = 0; k < 2; ++k) {
      const vec3 c = vec3(0.0, 0.0, k == 0 ? e.y : -e.y);
      const float s = sim_sphere_entry(o, u, c, e.x);
      if (s < best) {
        best = s;
        n = (o + s * u - c) / e.x;
      }
    }
  }
  return best;
}

#endif
