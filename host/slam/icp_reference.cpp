#include "host/slam/icp_reference.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>

namespace slamm::reference {
namespace {

struct Terms {
  std::array<double, SLAMM_ICP_TERMS> t{};
  void add(const std::array<float, 6>& j, float r, float w) {
    std::size_t k = 0;
    for (std::size_t a = 0; a < 6; ++a) {
      for (std::size_t b = a; b < 6; ++b) t[k++] += double{w * j[a] * j[b]};
    }
    for (std::size_t a = 0; a < 6; ++a) t[21 + a] += double{w * j[a] * r};
    t[27] += double{w * r * r};
  }
};

}  // namespace

IcpSystem icp_reduce(const IcpMaps& live, const IcpMaps& ref, const Intrinsics& k, const IcpParams& params,
                     int level, const Pose& ref_from_live) {
  const gpu::IcpPush p = make_icp_push(params, level, k, ref_from_live);
  const Eigen::Matrix<float, 3, 4> t = ref_from_live.matrix().topRows<3>().cast<float>();
  const auto huber = [&](float r) { return std::abs(r) <= p.huber ? 1.0f : p.huber / std::abs(r); };
  const int w = k.width, h = k.height;
  const auto sample = [&](float u, float v, float* value) {
    const int bx = static_cast<int>(std::floor(u)), by = static_cast<int>(std::floor(v));
    if (bx < 0 || by < 0 || bx + 1 >= w || by + 1 >= h) return false;
    for (int dy = 0; dy < 2; ++dy) {
      for (int dx = 0; dx < 2; ++dx) {
        if (ref.vertex->at(bx + dx, by + dy).w == 0.0f) return false;
      }
    }
    const float fx = u - static_cast<float>(bx), fy = v - static_cast<float>(by);
    const auto& in = *ref.intensity;
    const float top = in.at(bx, by) + (in.at(bx + 1, by) - in.at(bx, by)) * fx;
    const float bottom = in.at(bx, by + 1) + (in.at(bx + 1, by + 1) - in.at(bx, by + 1)) * fx;
    *value = top + (bottom - top) * fy;
    return true;
  };
  Terms terms;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const glm::vec4 pl = live.vertex->at(x, y), nl = live.normal->at(x, y);
      if (pl.w <= 0.0f || nl.w <= 0.0f) continue;
      const Eigen::Vector3f qe = t * Eigen::Vector4f(pl.x, pl.y, pl.z, 1.0f);
      const glm::vec3 q(qe.x(), qe.y(), qe.z());
      if (q.z <= 0.0f) continue;
      const float u = p.intrinsics.x * q.x / q.z + p.intrinsics.z, v = p.intrinsics.y * q.y / q.z + p.intrinsics.w;
      const int ux = static_cast<int>(std::floor(u + 0.5f)), uy = static_cast<int>(std::floor(v + 0.5f));
      if (ux < 0 || uy < 0 || ux >= w || uy >= h) continue;
      const glm::vec4 pr = ref.vertex->at(ux, uy), nr = ref.normal->at(ux, uy);
      const Eigen::Vector3f nqe = t.leftCols<3>() * Eigen::Vector3f(nl.x, nl.y, nl.z);
      const glm::vec3 nq(nqe.x(), nqe.y(), nqe.z()), n(nr);
      if (pr.w <= 0.0f || nr.w <= 0.0f || glm::distance(q, glm::vec3(pr)) >= p.max_distance ||
          glm::dot(nq, n) < p.min_normal_cos) {
        continue;
      }
      const float rg = p.geometric_scale * glm::dot(n, q - glm::vec3(pr));
      const glm::vec3 jn = p.geometric_scale * n, jw = p.geometric_scale * glm::cross(q, n);
      terms.add({jn.x, jn.y, jn.z, jw.x, jw.y, jw.z}, rg, huber(rg));
      terms.t[28] += 1.0;
      float i0, ix0, ix1, iy0, iy1;
      if (p.photometric_scale > 0.0f && sample(u, v, &i0) && sample(u - 1, v, &ix0) && sample(u + 1, v, &ix1) &&
          sample(u, v - 1, &iy0) && sample(u, v + 1, &iy1)) {
        const float rp = p.photometric_scale * (i0 - live.intensity->at(x, y));
        const float gx = 0.5f * p.photometric_scale * (ix1 - ix0), gy = 0.5f * p.photometric_scale * (iy1 - iy0);
        const float iz = 1.0f / q.z;
        const glm::vec3 g(gx * p.intrinsics.x * iz, gy * p.intrinsics.y * iz,
                          -(gx * p.intrinsics.x * q.x + gy * p.intrinsics.y * q.y) * iz * iz);
        const glm::vec3 gw = glm::cross(q, g);
        terms.add({g.x, g.y, g.z, gw.x, gw.y, gw.z}, rp, huber(rp));
      }
    }
  }
  std::vector<float> row(terms.t.begin(), terms.t.end());
  IcpSystem system;
  system.add_partials(row);
  return system;
}

}  // namespace slamm::reference
