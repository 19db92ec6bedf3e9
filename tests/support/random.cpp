#include "tests/support/random.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace slamm::test {

Image<std::uint16_t> random_depth_mm(std::mt19937& rng, int width, int height) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  struct Cell {
    float x, y, z0, gx, gy;
  };
  std::vector<Cell> cells(8);
  for (auto& c : cells) {
    c = {u(rng) * static_cast<float>(width), u(rng) * static_cast<float>(height), 0.4f + 4.6f * u(rng),
         (u(rng) - 0.5f) * 0.01f, (u(rng) - 0.5f) * 0.01f};
  }
  std::normal_distribution<float> noise(0.0f, 0.002f);
  Image<std::uint16_t> depth(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const float fx = static_cast<float>(x), fy = static_cast<float>(y);
      const Cell* best = &cells[0];
      float best_d = 1e30f;
      for (const auto& c : cells) {
        const float d = (fx - c.x) * (fx - c.x) + (fy - c.y) * (fy - c.y);
        if (d < best_d) {
          best_d = d;
          best = &c;
        }
      }
      const float z = best->z0 + best->gx * (fx - best->x) + best->gy * (fy - best->y) + noise(rng);
      const float r = u(rng);
      std::uint16_t v = static_cast<std::uint16_t>(std::clamp(z, 0.05f, 60.0f) * 1000.0f);
      if (r < 0.04f) v = 0;                                                       // hole
      else if (r < 0.045f) v = static_cast<std::uint16_t>(20 + rng() % 60);       // too near
      else if (r < 0.05f) v = static_cast<std::uint16_t>(9000 + rng() % 50000);  // too far
      depth.at(x, y) = v;
    }
  }
  return depth;
}

Image<float> random_depth_m(std::mt19937& rng, int width, int height) {
  const auto mm = random_depth_mm(rng, width, height);
  Image<float> out(width, height);
  for (std::size_t i = 0; i < mm.size(); ++i) {
    const float d = static_cast<float>(mm.pixels[i]) * 0.001f;
    out.pixels[i] = (d < 0.1f || d > 8.0f) ? 0.0f : d;
  }
  return out;
}

Image<glm::vec4> random_normals(std::mt19937& rng, int width, int height) {
  Image<glm::vec4> out(width, height);
  std::normal_distribution<float> g(0.0f, 1.0f);
  for (auto& n : out.pixels) {
    glm::vec3 v(g(rng), g(rng), -std::abs(g(rng)) - 0.2f);
    v /= std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    n = glm::vec4(v, rng() % 5 == 0 ? 0.0f : 1.0f);
  }
  return out;
}

Image<std::uint32_t> random_rgba(std::mt19937& rng, int width, int height) {
  Image<std::uint32_t> out(width, height);
  for (auto& p : out.pixels) p = static_cast<std::uint32_t>(rng());
  return out;
}

}  // namespace slamm::test
