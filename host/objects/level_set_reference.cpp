#include "host/objects/level_set_reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slamm::objects::reference {
namespace {

// The shader's constants, as float literals of the same digits.
constexpr float kInvPi = 0.31830988f;
constexpr float kTwoPi = 6.2831853f;
constexpr float kMinDenominator = 1e-6f;

// The foreground indicator H_eps (1 inside, where phi <= 0) and delta_eps = -dH/dphi.
float smoothed_heaviside(float phi, float epsilon) {
  return 0.5f - kInvPi * std::atan(phi / epsilon);
}

float smoothed_delta(float phi, float epsilon) {
  return epsilon * kInvPi / (epsilon * epsilon + phi * phi);
}

float distance_diffusivity(float s) {
  if (s > 1.0f) return 1.0f - 1.0f / s;
  if (s == 0.0f) return 1.0f;
  return std::sin(kTwoPi * s) / (kTwoPi * s);
}

struct Fluxes {
  float distance = 0.0f;
  float curvature = 0.0f;
  void add_face(float normal, float tangent, float min_gradient) {
    const float s = std::sqrt(normal * normal + tangent * tangent);
    distance += distance_diffusivity(s) * normal;
    curvature += normal / std::max(s, min_gradient);
  }
};

float evolve_pixel(const Image<float>& phi, const glm::vec2& post, int x, int y,
                   const gpu::LevelsetPush& p) {
  const auto at = [&](int dx, int dy) {
    return phi.at(std::clamp(x + dx, 0, phi.width - 1), std::clamp(y + dy, 0, phi.height - 1));
  };
  const float c = phi.at(x, y);
  const float w = at(-1, 0), e = at(1, 0), n = at(0, -1), s = at(0, 1);
  const float nw = at(-1, -1), ne = at(1, -1), sw = at(-1, 1), se = at(1, 1);
  Fluxes f;
  f.add_face(e - c, 0.25f * ((s + se) - (n + ne)), p.min_gradient);
  f.add_face(w - c, 0.25f * ((s + sw) - (n + nw)), p.min_gradient);
  f.add_face(s - c, 0.25f * ((e + se) - (w + sw)), p.min_gradient);
  f.add_face(n - c, 0.25f * ((e + ne) - (w + nw)), p.min_gradient);
  const float h = smoothed_heaviside(c, p.epsilon);
  const float d = smoothed_delta(c, p.epsilon);
  const float denominator = std::max(post.x * h + post.y * (1.0f - h), kMinDenominator);
  const float data = d * (post.x - post.y) / denominator;
  const float speed =
      -p.data_weight * data + p.distance_weight * f.distance + p.curvature_weight * d * f.curvature;
  return c + p.time_step * speed;
}

}  // namespace

Image<float> evolve_once(const Image<float>& phi, const Image<glm::vec2>& posteriors,
                         const Image<std::uint32_t>& domain, const gpu::LevelsetPush& push) {
  if (posteriors.width != phi.width || posteriors.height != phi.height ||
      domain.width != phi.width || domain.height != phi.height ||
      push.size.x != static_cast<unsigned>(phi.width) ||
      push.size.y != static_cast<unsigned>(phi.height)) {
    throw std::invalid_argument("level set reference: image sizes differ");
  }
  Image<float> out = phi;
  const int x0 = static_cast<int>(push.roi_origin.x), y0 = static_cast<int>(push.roi_origin.y);
  for (int y = y0; y < y0 + static_cast<int>(push.roi_size.y); ++y) {
    for (int x = x0; x < x0 + static_cast<int>(push.roi_size.x); ++x) {
      if (domain.at(x, y) != 0) out.at(x, y) = evolve_pixel(phi, posteriors.at(x, y), x, y, push);
    }
  }
  return out;
}

Image<std::uint32_t> heaviside_mask(const Image<float>& phi) {
  Image<std::uint32_t> mask(phi.width, phi.height);
  for (std::size_t i = 0; i < phi.size(); ++i) mask.pixels[i] = phi.pixels[i] <= 0.0f ? 1u : 0u;
  return mask;
}

}  // namespace slamm::objects::reference
