#include "host/slam/synthetic_frame.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <random>
#include <vector>

namespace slamm {
namespace {

struct Box {
  glm::vec3 lo, hi;
  std::uint32_t colour;
};

// Ray/box slab test; returns the entry distance.
std::optional<float> hit(const Box& b, glm::vec3 dir) {
  float t0 = 0.0f, t1 = std::numeric_limits<float>::max();
  for (int a = 0; a < 3; ++a) {
    const float inv = 1.0f / dir[a];
    float n = b.lo[a] * inv, f = b.hi[a] * inv;
    if (n > f) std::swap(n, f);
    t0 = std::max(t0, n);
    t1 = std::min(t1, f);
  }
  if (t0 > t1 || t0 <= 0.0f) return std::nullopt;
  return t0;
}

}  // namespace

SyntheticFrame make_synthetic_frame(std::uint32_t seed, int width, int height, float dropout) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  SyntheticFrame f;
  f.intrinsics = {585.0f * static_cast<float>(width) / 640.0f, 585.0f * static_cast<float>(width) / 640.0f,
                  static_cast<float>(width) / 2.0f, static_cast<float>(height) / 2.0f, width, height};
  f.depth = Image<std::uint16_t>(width, height);
  f.rgba = Image<std::uint32_t>(width, height);

  // Camera looks along +z, tilted down at the table: the table is the plane y = 0.4 (y down),
  // the wall the plane z = 2.5. Boxes stand on the table.
  std::vector<Box> boxes;
  for (int i = 0; i < 5; ++i) {
    const glm::vec3 size(0.08f + 0.15f * u(rng), 0.05f + 0.2f * u(rng), 0.08f + 0.15f * u(rng));
    const glm::vec3 centre(-0.6f + 1.2f * u(rng), 0.4f - size.y / 2, 1.0f + 1.0f * u(rng));
    boxes.push_back({centre - size / 2.0f, centre + size / 2.0f,
                     0xff000000u | static_cast<std::uint32_t>(rng() & 0x00ffffffu)});
  }
  std::normal_distribution<float> noise(0.0f, 0.001f);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const glm::vec3 dir((static_cast<float>(x) - f.intrinsics.cx) / f.intrinsics.fx,
                          (static_cast<float>(y) - f.intrinsics.cy) / f.intrinsics.fy, 1.0f);
      float t = 2.5f;  // wall
      std::uint32_t colour = ((x / 32 + y / 32) % 2) ? 0xffb0b0b0u : 0xff808080u;
      if (dir.y > 0.0f && 0.4f / dir.y < t) {  // table
        t = 0.4f / dir.y;
        const glm::vec3 p = t * dir;
        colour = (static_cast<int>(std::floor(p.x * 10) + std::floor(p.z * 10)) & 1) ? 0xff3060a0u : 0xff2a5080u;
      }
      for (const auto& b : boxes) {
        if (const auto tb = hit(b, dir); tb && *tb < t) {
          t = *tb;
          colour = b.colour;
        }
      }
      const float z = t + noise(rng);  // dir.z == 1, so t is the depth
      f.depth.at(x, y) = u(rng) < dropout ? 0 : static_cast<std::uint16_t>(std::lround(z * 1000.0f));
      f.rgba.at(x, y) = colour;
    }
  }
  return f;
}

}  // namespace slamm
