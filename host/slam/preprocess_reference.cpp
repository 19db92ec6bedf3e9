#include "host/slam/preprocess_reference.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>

namespace slamm::reference {

Image<float> depth_to_metres(const Image<std::uint16_t>& raw, const PreprocessParams& params) {
  Image<float> out(raw.width, raw.height);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::uint16_t v = raw.pixels[i];
    const float d = static_cast<float>(v) * params.depth_scale;
    out.pixels[i] = (v == 0 || d < params.min_depth || d > params.max_depth) ? 0.0f : d;
  }
  return out;
}

Image<float> bilateral(const Image<float>& depth, const PreprocessParams& params) {
  Image<float> out(depth.width, depth.height);
  const float inv_s = 0.5f / (params.sigma_space * params.sigma_space);
  const float inv_r = 0.5f / (params.sigma_range * params.sigma_range);
  const int r = params.radius;
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 0; x < depth.width; ++x) {
      const float centre = depth.at(x, y);
      if (centre <= 0.0f) continue;
      float sum = 0.0f, weight = 0.0f;
      for (int qy = std::max(y - r, 0); qy <= std::min(y + r, depth.height - 1); ++qy) {
        for (int qx = std::max(x - r, 0); qx <= std::min(x + r, depth.width - 1); ++qx) {
          const float d = depth.at(qx, qy);
          if (d <= 0.0f) continue;
          const auto dx = static_cast<float>(qx - x), dy = static_cast<float>(qy - y);
          const float dd = d - centre;
          const float w = std::exp(-(dx * dx + dy * dy) * inv_s - dd * dd * inv_r);
          sum += w * d;
          weight += w;
        }
      }
      out.at(x, y) = sum / weight;
    }
  }
  return out;
}

Image<float> intensity(const Image<std::uint32_t>& rgba) {
  Image<float> out(rgba.width, rgba.height);
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    const std::uint32_t c = rgba.pixels[i];
    const float r = static_cast<float>(c & 0xffu) / 255.0f;
    const float g = static_cast<float>((c >> 8) & 0xffu) / 255.0f;
    const float b = static_cast<float>((c >> 16) & 0xffu) / 255.0f;
    out.pixels[i] = 0.299f * r + 0.587f * g + 0.114f * b;
  }
  return out;
}

Level pyramid_down(const Level& fine, const PreprocessParams& params) {
  const int w = fine.depth.width / 2, h = fine.depth.height / 2;
  Level coarse{Image<float>(w, h), Image<float>(w, h)};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int cx[4] = {2 * x, 2 * x + 1, 2 * x, 2 * x + 1};
      const int cy[4] = {2 * y, 2 * y, 2 * y + 1, 2 * y + 1};
      float nearest = 0.0f, intensity_sum = 0.0f;
      for (int k = 0; k < 4; ++k) {
        const float d = fine.depth.at(cx[k], cy[k]);
        if (d > 0.0f && (nearest == 0.0f || d < nearest)) nearest = d;
        intensity_sum += fine.intensity.at(cx[k], cy[k]);
      }
      float sum = 0.0f, count = 0.0f;
      for (int k = 0; k < 4; ++k) {
        const float d = fine.depth.at(cx[k], cy[k]);
        if (d > 0.0f && d - nearest <= params.depth_jump) {
          sum += d;
          count += 1.0f;
        }
      }
      coarse.depth.at(x, y) = count > 0.0f ? sum / count : 0.0f;
      coarse.intensity.at(x, y) = 0.25f * intensity_sum;
    }
  }
  return coarse;
}

Image<glm::vec4> vertex_map(const Image<float>& depth, const Intrinsics& k) {
  Image<glm::vec4> out(depth.width, depth.height, glm::vec4(0.0f));
  for (int y = 0; y < depth.height; ++y) {
    for (int x = 0; x < depth.width; ++x) {
      const float d = depth.at(x, y);
      if (d <= 0.0f) continue;
      out.at(x, y) = {(static_cast<float>(x) - k.cx) / k.fx * d,
                      (static_cast<float>(y) - k.cy) / k.fy * d, d, 1.0f};
    }
  }
  return out;
}

Image<glm::vec4> normal_map(const Image<glm::vec4>& vertex, const PreprocessParams& params) {
  Image<glm::vec4> out(vertex.width, vertex.height, glm::vec4(0.0f));
  for (int y = 1; y + 1 < vertex.height; ++y) {
    for (int x = 1; x + 1 < vertex.width; ++x) {
      const glm::vec4 c = vertex.at(x, y), l = vertex.at(x - 1, y), r = vertex.at(x + 1, y),
                      u = vertex.at(x, y - 1), d = vertex.at(x, y + 1);
      const float limit = params.normal_jump_ratio * c.z;
      const bool valid = c.w > 0 && l.w > 0 && r.w > 0 && u.w > 0 && d.w > 0 &&
                         std::abs(l.z - c.z) <= limit && std::abs(r.z - c.z) <= limit &&
                         std::abs(u.z - c.z) <= limit && std::abs(d.z - c.z) <= limit;
      const glm::vec3 n = glm::cross(glm::vec3(r - l), glm::vec3(d - u));
      const float len = glm::length(n);
      if (!valid || len <= 0.0f) continue;
      const glm::vec3 unit = n / len;
      out.at(x, y) = glm::vec4(glm::dot(unit, glm::vec3(c)) > 0.0f ? -unit : unit, 1.0f);
    }
  }
  return out;
}

Preprocessed preprocess(const Image<std::uint16_t>& raw, const Image<std::uint32_t>& rgba,
                        const Intrinsics& k, const PreprocessParams& params) {
  Preprocessed out;
  out.raw_metres = depth_to_metres(raw, params);
  Level level{bilateral(out.raw_metres, params), intensity(rgba)};
  for (int l = 0; l < params.levels; ++l) {
    if (l > 0) level = pyramid_down(level, params);
    PreprocessedLevel p;
    p.vertex = vertex_map(level.depth, k.level(l));
    p.normal = normal_map(p.vertex, params);
    p.depth = level.depth;
    p.intensity = level.intensity;
    out.levels.push_back(std::move(p));
  }
  return out;
}

}  // namespace slamm::reference
