#version 460
// L: one explicit Euler step of the level-set evolution of a 2D SDF phi inside a tracking
// domain (Bibby & Reid 2008 pixel-wise posteriors, Li et al. 2010 DRLSE). Reads phi_in, writes
// phi_out (ping-pong), so one dispatch is exactly one iteration.
//
// Sign convention (DESIGN.md): the foreground is phi <= 0. The smoothed Heaviside is therefore
// the foreground indicator H(phi) = 1/2 (1 - 2/pi atan(phi / eps)), 1 deep inside, 0 far
// outside, and delta(phi) = (eps / pi) / (eps^2 + phi^2) = -dH/dphi >= 0. Ascending the
// log-posterior sum log(P_f H + P_b (1 - H)) gives
//
//   dphi/dt = -w_data delta (P_f - P_b) / (P_f H + P_b (1 - H))     pixels that look like the
//                                                                   foreground sink below 0
//           + mu div(d_p(|grad phi|) grad phi)                      DRLSE, double-well p2:
//                                                                   |grad phi| -> 1 (or 0)
//           + nu delta div(grad phi / |grad phi|)                   length penalty (curvature)
//
// with d_p(s) = sin(2 pi s) / (2 pi s) for s <= 1, 1 - 1/s beyond. Both divergences are taken as
// fluxes through the four faces of the pixel (the gradient at a face: the difference across it,
// and the average of the two central differences along it), a 3x3 stencil that reduces to the
// 5-point Laplacian where d_p = 1. Explicit stability wants mu * dt <= 1/4.
//
// Neighbours outside the image repeat the edge (no flux through the border). Pixels of the
// window outside the domain mask, and their phi, pass through unchanged; pixels outside the
// window are not written (LevelSet keeps both ping-pong buffers equal there).
#extension GL_GOOGLE_include_directive : require
#include "levelset_common.glsl"

// Inputs are texel buffers (engine/texel_view.h says why).
layout(binding = 0, r32f) uniform readonly imageBuffer phi_texels;
layout(binding = 1, r32f) uniform readonly imageBuffer posterior;  // (P_f, P_b) per pixel
layout(binding = 2, r32ui) uniform readonly uimageBuffer domain;     // non-zero = in

float phi_in(uint i) { return imageLoad(phi_texels, int(i)).x; }
layout(std430, binding = 3) writeonly buffer PhiOut { float phi_out[]; };

const float kInvPi = 0.31830988;
const float kTwoPi = 6.2831853;
// Floor of the data term's denominator, so a pixel whose colour neither model has seen (both
// posteriors 0) cannot divide by zero.
const float kMinDenominator = 1e-6;

float phi_at(ivec2 q) {
  q = clamp(q, ivec2(0), ivec2(p.size) - 1);
  return phi_in(uint(q.y) * p.size.x + uint(q.x));
}

float heaviside(float phi) { return 0.5 - kInvPi * atan(phi / p.epsilon); }

float delta(float phi) { return p.epsilon * kInvPi / (p.epsilon * p.epsilon + phi * phi); }

// d_p(s) = p2'(s) / s of the double-well potential.
float distance_diffusivity(float s) {
  if (s > 1.0) return 1.0 - 1.0 / s;
  if (s == 0.0) return 1.0;
  return sin(kTwoPi * s) / (kTwoPi * s);
}

// normal: the difference across the face (neighbour - centre); tangent: the gradient along it.
void add_face(float normal, float tangent, inout float distance_flux, inout float curvature_flux) {
  const float s = sqrt(normal * normal + tangent * tangent);
  distance_flux += distance_diffusivity(s) * normal;
  curvature_flux += normal / max(s, p.min_gradient);
}

void main() {
  ivec2 pixel;
  uint i;
  if (!levelset_pixel(pixel, i)) return;
  const float c = phi_in(i);
  if (imageLoad(domain, int(i)).x == 0u) {
    phi_out[i] = c;
    return;
  }
  const float w = phi_at(pixel + ivec2(-1, 0)), e = phi_at(pixel + ivec2(1, 0));
  const float n = phi_at(pixel + ivec2(0, -1)), s = phi_at(pixel + ivec2(0, 1));
  const float nw = phi_at(pixel + ivec2(-1, -1)), ne = phi_at(pixel + ivec2(1, -1));
  const float sw = phi_at(pixel + ivec2(-1, 1)), se = phi_at(pixel + ivec2(1, 1));

  float distance_flux = 0.0;
  float curvature_flux = 0.0;
  add_face(e - c, 0.25 * ((s + se) - (n + ne)), distance_flux, curvature_flux);
  add_face(w - c, 0.25 * ((s + sw) - (n + nw)), distance_flux, curvature_flux);
  add_face(s - c, 0.25 * ((e + se) - (w + sw)), distance_flux, curvature_flux);
  add_face(n - c, 0.25 * ((e + ne) - (w + nw)), distance_flux, curvature_flux);

  // Two r32f texels rather than one rg32f: rg32f would need shaderStorageImageExtendedFormats.
  const vec2 post = vec2(imageLoad(posterior, int(2u * i)).x, imageLoad(posterior, int(2u * i + 1u)).x);
  const float h = heaviside(c);
  const float d = delta(c);
  const float denominator = max(post.x * h + post.y * (1.0 - h), kMinDenominator);
  const float data = d * (post.x - post.y) / denominator;
  const float speed = -p.data_weight * data + p.distance_weight * distance_flux +
                      p.curvature_weight * d * curvature_flux;
  phi_out[i] = c + p.time_step * speed;
}
