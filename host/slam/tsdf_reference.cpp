#include "host/slam/tsdf_reference.h"

#include <glm/gtc/packing.hpp>
#include <glm/packing.hpp>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <algorithm>
#include <cmath>

#include "host/slam/tsdf_volume.h"
#include "tsdf_push.h"

namespace slamm::reference {
namespace {

// Storage precision of the GPU volume.
float as_half(float v) { return glm::unpackHalf1x16(glm::packHalf1x16(v)); }

// Mirrors depth_at in shaders/fusion/integrate.comp: inverse depth interpolated bilinearly at
// the sub-pixel projection where the four pixels are valid and agree within mu.
float depth_at(const Image<float>& depth, float u, float v, float nearest, float mu) {
  const int bx = static_cast<int>(std::floor(u)), by = static_cast<int>(std::floor(v));
  if (bx < 0 || by < 0 || bx + 1 >= depth.width || by + 1 >= depth.height) return nearest;
  const float d[4] = {depth.at(bx, by), depth.at(bx + 1, by), depth.at(bx, by + 1), depth.at(bx + 1, by + 1)};
  const float lo = std::min(std::min(d[0], d[1]), std::min(d[2], d[3]));
  const float hi = std::max(std::max(d[0], d[1]), std::max(d[2], d[3]));
  if (lo <= 0.0f || hi - lo >= mu) return nearest;
  const float fx = u - static_cast<float>(bx), fy = v - static_cast<float>(by);
  const auto lerp = [](float a, float b, float t) { return a + (b - a) * t; };
  return 1.0f / lerp(lerp(1.0f / d[0], 1.0f / d[1], fx), lerp(1.0f / d[2], 1.0f / d[3], fx), fy);
}

}  // namespace

void integrate(TsdfGrid& grid, const Image<float>& depth, const Image<glm::vec4>& normal,
               const Image<std::uint32_t>& rgba,
               const Image<std::uint32_t>* mask, const Intrinsics& k, const Pose& world_from_camera,
               const FusionSettings& settings) {
  const Pose camera_from_volume = world_from_camera.inverse() * grid.world_from_volume;
  const Eigen::Matrix<float, 3, 4> t = camera_from_volume.matrix().topRows<3>().cast<float>();
  const auto voxel = static_cast<float>(grid.voxel_size);
  const auto mu = static_cast<float>(grid.truncation);
  // Free space is fused only in bricks that held a surface before the frame (integrate.comp).
  const std::vector<std::uint32_t> flags = brick_flags(grid);
  const int bricks = grid.n / SLAMM_BRICK;
  for (int z = 0; z < grid.n; ++z) {
    for (int y = 0; y < grid.n; ++y) {
      for (int x = 0; x < grid.n; ++x) {
        const Eigen::Vector4f pv((static_cast<float>(x) + 0.5f) * voxel, (static_cast<float>(y) + 0.5f) * voxel,
                                 (static_cast<float>(z) + 0.5f) * voxel, 1.0f);
        const Eigen::Vector3f pc = t * pv;
        if (pc.z() <= 0.0f) continue;
        const float u = k.fx * pc.x() / pc.z() + k.cx, v = k.fy * pc.y() / pc.z() + k.cy;
        const int px = static_cast<int>(std::floor(u + 0.5f));
        const int py = static_cast<int>(std::floor(v + 0.5f));
        if (px < 0 || py < 0 || px >= depth.width || py >= depth.height) continue;
        if (depth.at(px, py) <= 0.0f) continue;
        const std::uint32_t m = mask ? mask->at(px, py) : 1u;
        if (m == 0) continue;
        const bool forget = settings.heal && m == 2;
        const float d = depth_at(depth, u, v, depth.at(px, py), mu);
        const glm::vec4 nv = normal.at(px, py);
        const float along_normal =
            nv.w > 0.0f ? std::max(std::abs(nv.x * pc.x() / pc.z() + nv.y * pc.y() / pc.z() + nv.z),
                                   static_cast<float>(SLAMM_MIN_SDF_COS))
                        : 1.0f;
        const float sdf = (d - pc.z()) * along_normal;
        if (sdf < -mu) continue;
        const float f = std::min(1.0f, sdf / mu);
        const auto brick = static_cast<std::size_t>(((z / SLAMM_BRICK) * bricks + y / SLAMM_BRICK) * bricks + x / SLAMM_BRICK);
        if (f >= 1.0f && flags[brick] == 0u && !settings.all_free_space) continue;
        const std::size_t i = grid.index(x, y, z);
        const float w = forget ? 0.0f : grid.weight[i];
        const float f_old = w > 0 ? grid.tsdf[i] : 0.0f;
        grid.tsdf[i] = as_half((f_old * w + f) / (w + 1.0f));
        grid.weight[i] = as_half(std::min(w + 1.0f, settings.max_weight));
        if (std::abs(sdf) < mu) {
          const glm::vec4 old = glm::unpackUnorm4x8(grid.rgba[i]);
          const float cw = forget ? 0.0f : std::round(old.w * 255.0f);
          // As integrate.comp: the colour of the surface point nearest the voxel.
          int cx = px, cy = py;
          if (nv.w > 0.0f) {
            const Eigen::Vector3f ps = pc - sdf * Eigen::Vector3f(nv.x, nv.y, nv.z);
            const int sx = static_cast<int>(std::floor(k.fx * ps.x() / ps.z() + k.cx + 0.5f));
            const int sy = static_cast<int>(std::floor(k.fy * ps.y() / ps.z() + k.cy + 0.5f));
            if (ps.z() > 0.0f && sx >= 0 && sy >= 0 && sx < depth.width && sy < depth.height) {
              cx = sx;
              cy = sy;
            }
          }
          const glm::vec4 fresh = glm::unpackUnorm4x8(rgba.at(cx, cy));
          const glm::vec3 colour = (glm::vec3(old) * cw + glm::vec3(fresh)) / (cw + 1.0f);
          grid.rgba[i] = glm::packUnorm4x8(glm::vec4(colour, std::min(cw + 1.0f, 255.0f) / 255.0f));
        }
      }
    }
  }
}

namespace {

struct Sampler {
  const TsdfGrid& g;
  float tsdf_at(int x, int y, int z, bool* observed) const {
    if (x < 0 || y < 0 || z < 0 || x >= g.n || y >= g.n || z >= g.n) {
      *observed = false;
      return 1.0f;
    }
    const std::size_t i = g.index(x, y, z);
    if (g.weight[i] <= 0.0f) *observed = false;
    return g.weight[i] > 0.0f ? g.tsdf[i] : 1.0f;
  }
  float nearest(const glm::vec3& pos) const {
    bool ignored = true;
    return tsdf_at(static_cast<int>(std::floor(pos.x)), static_cast<int>(std::floor(pos.y)),
                   static_cast<int>(std::floor(pos.z)), &ignored);
  }
  // (value, trusted) as tsdf_trilinear() in tsdf_sample.glsl.
  std::pair<float, bool> trilinear(const glm::vec3& pos) const {
    const glm::vec3 q = pos - 0.5f;
    const glm::ivec3 base(glm::floor(q));
    const glm::vec3 f = q - glm::vec3(base);
    float value = 0.0f, total = 0.0f;
    for (int i = 0; i < 8; ++i) {
      const glm::ivec3 o(i & 1, (i >> 1) & 1, (i >> 2) & 1);
      bool observed = true;
      const float t = tsdf_at(base.x + o.x, base.y + o.y, base.z + o.z, &observed);
      if (!observed) continue;
      const glm::vec3 w = glm::mix(1.0f - f, f, glm::vec3(o));
      value += w.x * w.y * w.z * t;
      total += w.x * w.y * w.z;
    }
    return total >= 0.25f ? std::pair{value / total, true} : std::pair{1.0f, false};
  }
  // Trilinear colour over the coloured voxels of the cell inside the volume (tsdf_gradient()).
  glm::vec3 colour(const glm::vec3& pos) const {
    const glm::vec3 q = pos - 0.5f;
    const glm::ivec3 base(glm::floor(q));
    const glm::vec3 f = q - glm::vec3(base);
    glm::vec3 sum(0.0f);
    float total = 0.0f;
    for (int i = 0; i < 8; ++i) {
      const glm::ivec3 o(i & 1, (i >> 1) & 1, (i >> 2) & 1);
      const glm::ivec3 c = base + o;
      if (c.x < 0 || c.y < 0 || c.z < 0 || c.x >= g.n || c.y >= g.n || c.z >= g.n) continue;
      const glm::vec4 rgbw = glm::unpackUnorm4x8(g.rgba[g.index(c.x, c.y, c.z)]);
      if (rgbw.w <= 0.0f) continue;
      const glm::vec3 w = glm::mix(1.0f - f, f, glm::vec3(o));
      sum += w.x * w.y * w.z * glm::vec3(rgbw);
      total += w.x * w.y * w.z;
    }
    return total > 0.0f ? sum / total : glm::vec3(0.0f);
  }
};

}  // namespace

RaycastResult raycast(const TsdfGrid& grid, const Intrinsics& k, const Pose& world_from_camera, float near_plane,
                      float far_plane) {
  const int w = k.width, h = k.height;
  RaycastResult out{Image<float>(w, h), Image<glm::vec4>(w, h, glm::vec4(0.0f)), Image<glm::vec4>(w, h, glm::vec4(0.0f)),
                    Image<std::uint32_t>(w, h), Image<float>(w, h), Image<float>(w, h)};
  const Pose volume_from_camera = grid.world_from_volume.inverse() * world_from_camera;
  const Eigen::Matrix3f r_vc = volume_from_camera.linear().cast<float>();
  const Eigen::Matrix3f r_cv = r_vc.transpose();
  const auto voxel = static_cast<float>(grid.voxel_size);
  const Eigen::Vector3f origin_e = volume_from_camera.translation().cast<float>() / voxel;
  const glm::vec3 origin(origin_e.x(), origin_e.y(), origin_e.z());
  const float mu_voxels = static_cast<float>(grid.truncation) / voxel;
  const Sampler sampler{grid};
  const std::vector<std::uint32_t> flags = brick_flags(grid);
  for (int py = 0; py < h; ++py) {
    for (int px = 0; px < w; ++px) {
      const Eigen::Vector3f ray_c((static_cast<float>(px) - k.cx) / k.fx, (static_cast<float>(py) - k.cy) / k.fy, 1.0f);
      const Eigen::Vector3f dir_e = r_vc * ray_c / voxel;
      const glm::vec3 dir(dir_e.x(), dir_e.y(), dir_e.z());
      const glm::vec3 inv = 1.0f / dir;
      const glm::vec3 a = -origin * inv, b = (glm::vec3(static_cast<float>(grid.n)) - origin) * inv;
      const glm::vec3 lo = glm::min(a, b), hi = glm::max(a, b);
      float t = std::max(std::max(std::max(lo.x, lo.y), lo.z), near_plane);
      const float t_end = std::min(std::min(std::min(hi.x, hi.y), hi.z), far_plane);
      if (t >= t_end) continue;
      const float per_voxel = 1.0f / glm::length(dir);
      float t_prev = t, f_prev = 1.0f, t_hit = -1.0f;
      bool have_prev = false;
      while (t < t_end) {
        const glm::vec3 pos = origin + t * dir;
        const glm::ivec3 cell(glm::floor(pos));
        if (cell.x >= 0 && cell.y >= 0 && cell.z >= 0 && cell.x < grid.n && cell.y < grid.n && cell.z < grid.n) {
          const glm::ivec3 brick = cell / 8;
          const int bricks = grid.n / 8;
          const int regions = (bricks + SLAMM_REGION_BRICKS - 1) / SLAMM_REGION_BRICKS;
          const glm::ivec3 region = brick / SLAMM_REGION_BRICKS;
          const std::size_t region_flag = static_cast<std::size_t>(bricks * bricks * bricks) +
                                          static_cast<std::size_t>((region.z * regions + region.y) * regions + region.x);
          float box = 0.0f;
          glm::vec3 corner(0.0f);
          if (flags[region_flag] == 0u) {
            box = static_cast<float>(SLAMM_REGION_BRICKS * 8);
            corner = glm::vec3(region) * box;
          } else if (flags[static_cast<std::size_t>((brick.z * bricks + brick.y) * bricks + brick.x)] == 0u) {
            box = 8.0f;
            corner = glm::vec3(brick) * box;
          }
          if (box > 0.0f) {
            const glm::vec3 ta = (corner - origin) / dir, tb = (corner + box - origin) / dir;
            const glm::vec3 far_side = glm::max(ta, tb);
            const float exit_t = std::min(std::min(far_side.x, far_side.y), far_side.z);
            t_prev = std::max(exit_t, t);
            f_prev = 1.0f;
            have_prev = true;
            t = t_prev + 0.01f * per_voxel;
            continue;
          }
        }
        const float coarse = sampler.nearest(pos);
        if (coarse < 1.0f) {
          const auto [value, observed] = sampler.trilinear(pos);
          if (observed) {
            if (have_prev && f_prev > 0.0f && value < 0.0f) {
              t_hit = t_prev + (t - t_prev) * f_prev / (f_prev - value);
              break;
            }
            if (value < 0.0f) break;
            t_prev = t;
            f_prev = value;
            have_prev = true;
          } else {
            have_prev = false;
          }
        } else {
          have_prev = false;
        }
        t += std::max(1.0f, 0.8f * mu_voxels * coarse) * per_voxel;
      }
      if (t_hit < 0.0f) continue;
      const glm::vec3 hit = origin + t_hit * dir;
      const auto diff = [&](glm::vec3 e) { return sampler.trilinear(hit + e).first - sampler.trilinear(hit - e).first; };
      const glm::vec3 gradient(diff({1, 0, 0}), diff({0, 1, 0}), diff({0, 0, 1}));
      const float g = glm::length(gradient);
      if (g <= 0.0f) continue;
      const Eigen::Vector3f n_e = r_cv * Eigen::Vector3f(gradient.x / g, gradient.y / g, gradient.z / g);
      glm::vec3 n_c(n_e.x(), n_e.y(), n_e.z());
      const glm::vec3 point = glm::vec3(ray_c.x(), ray_c.y(), ray_c.z()) * t_hit;
      const glm::vec3 to_camera = -glm::normalize(point);
      if (glm::dot(n_c, to_camera) < 0.0f) n_c = -n_c;
      const glm::vec3 colour = sampler.colour(hit);
      out.depth.at(px, py) = t_hit;
      out.vertex.at(px, py) = glm::vec4(point, 1.0f);
      out.normal.at(px, py) = glm::vec4(n_c, 1.0f);
      out.rgba.at(px, py) = glm::packUnorm4x8(glm::vec4(colour, 1.0f));
      out.intensity.at(px, py) = glm::dot(colour, glm::vec3(0.299f, 0.587f, 0.114f));
      const float lambert = std::max(glm::dot(n_c, to_camera), 0.0f);
      out.gray.at(px, py) = 0.1f + 0.75f * lambert + 0.15f * std::pow(lambert, 16.0f);
    }
  }
  return out;
}

}  // namespace slamm::reference
