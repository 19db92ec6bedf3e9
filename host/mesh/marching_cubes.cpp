#include "host/mesh/marching_cubes.h"

#include <Eigen/Core>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "host/mesh/marching_cubes_tables.h"

namespace slamm {
namespace {

constexpr std::uint32_t kNoVertex = std::numeric_limits<std::uint32_t>::max();

// Per-voxel bits of one z slice, computed once per slice instead of once per cube corner.
constexpr std::uint8_t kNegative = 1;  // tsdf < iso: inside, behind the surface
constexpr std::uint8_t kObserved = 2;  // weight > min_weight and a finite tsdf

// Where the vertex of each cube edge is stored: the voxel at the edge's lower end, as an offset
// from the cube's origin voxel, and the axis the edge runs along.
struct EdgeSlot {
  int axis;
  int dx, dy, dz;
};

constexpr std::array<EdgeSlot, 12> make_edge_slots() {
  std::array<EdgeSlot, 12> slots{};
  for (std::size_t e = 0; e < slots.size(); ++e) {
    const auto& a = mc::kCornerOffset[static_cast<std::size_t>(mc::kEdgeCorners[e][0])];
    const auto& b = mc::kCornerOffset[static_cast<std::size_t>(mc::kEdgeCorners[e][1])];
    int axis = 0;
    while (a[static_cast<std::size_t>(axis)] == b[static_cast<std::size_t>(axis)]) ++axis;
    slots[e] = {axis, std::min(a[0], b[0]), std::min(a[1], b[1]), std::min(a[2], b[2])};
  }
  return slots;
}
constexpr std::array<EdgeSlot, 12> kEdgeSlots = make_edge_slots();

std::uint8_t lerp_channel(std::uint32_t a, std::uint32_t b, int shift, float t) {
  const auto ca = static_cast<float>((a >> shift) & 0xffu);
  const auto cb = static_cast<float>((b >> shift) & 0xffu);
  return static_cast<std::uint8_t>(std::clamp(std::lround(ca + t * (cb - ca)), 0L, 255L));
}

// The extraction state: the output mesh plus, for the two z slices of the current layer of
// cubes, which vertex (if any) each voxel edge already has. Edges along x and y are kept per
// slice (lower and upper), edges along z for the layer between them, so each crossing becomes
// exactly one vertex however many cubes share it, in O(n^2) memory.
class Extractor {
 public:
  Extractor(const TsdfGrid& grid, float iso, float min_weight)
      : grid_(grid),
        iso_(iso),
        min_weight_(min_weight),
        n_(static_cast<std::size_t>(grid.n)),
        slice_(n_ * n_),
        state_lo_(slice_),
        state_hi_(slice_),
        x_lo_(slice_, kNoVertex),
        y_lo_(slice_, kNoVertex),
        x_hi_(slice_, kNoVertex),
        y_hi_(slice_, kNoVertex),
        z_mid_(slice_, kNoVertex),
        rotation_(grid.world_from_volume.linear()),
        translation_(grid.world_from_volume.translation()),
        // A mirroring volume pose would turn every triangle inside out; undo it.
        mirrored_(rotation_.determinant() < 0),
        with_colour_(!grid.rgba.empty()) {}

  Mesh run() {
    classify(0, state_lo_);
    for (std::size_t z = 0; z + 1 < n_; ++z) {
      classify(z + 1, state_hi_);
      layer(z);
      std::swap(state_lo_, state_hi_);
      std::swap(x_lo_, x_hi_);
      std::swap(y_lo_, y_hi_);
      std::fill(x_hi_.begin(), x_hi_.end(), kNoVertex);
      std::fill(y_hi_.begin(), y_hi_.end(), kNoVertex);
      std::fill(z_mid_.begin(), z_mid_.end(), kNoVertex);
    }
    return std::move(mesh_);
  }

 private:
  void classify(std::size_t z, std::vector<std::uint8_t>& state) const {
    const float* tsdf = grid_.tsdf.data() + z * slice_;
    const float* weight = grid_.weight.data() + z * slice_;
    for (std::size_t i = 0; i < slice_; ++i) {
      const float v = tsdf[i];
      const bool negative = v < iso_;
      const bool observed = weight[i] > min_weight_ && std::isfinite(v);
      state[i] = static_cast<std::uint8_t>((negative ? kNegative : 0) | (observed ? kObserved : 0));
    }
  }

  void layer(std::size_t z) {
    const std::size_t n = n_;
    for (std::size_t y = 0; y + 1 < n; ++y) {
      const std::uint8_t* lo = state_lo_.data() + y * n;
      const std::uint8_t* hi = state_hi_.data() + y * n;
      for (std::size_t x = 0; x + 1 < n; ++x) {
        // Corner order of marching_cubes_tables.h: the lower slice's square, then the upper's.
        const std::array<std::uint8_t, 8> s = {lo[x], lo[x + 1], lo[x + n + 1], lo[x + n],
                                               hi[x], hi[x + 1], hi[x + n + 1], hi[x + n]};
        unsigned cube = 0;
        unsigned observed = kObserved;
        for (unsigned c = 0; c < 8; ++c) {
          cube |= static_cast<unsigned>(s[c] & kNegative) << c;
          observed &= s[c];
        }
        if (cube == 0 || cube == 255 || observed == 0) continue;
        emit(x, y, z, cube);
      }
    }
  }

  void emit(std::size_t x, std::size_t y, std::size_t z, unsigned cube) {
    std::array<std::uint32_t, 12> vertex{};
    const unsigned edges = mc::kEdgeTable[cube];
    for (std::size_t e = 0; e < 12; ++e) {
      if ((edges >> e) & 1u) vertex[e] = vertex_on(e, x, y, z);
    }
    const auto& triangles = mc::kTriangleTable[cube];
    for (std::size_t t = 0; t < triangles.size() && triangles[t] >= 0; t += 3) {
      const std::uint32_t a = vertex[static_cast<std::size_t>(triangles[t])];
      const std::uint32_t b = vertex[static_cast<std::size_t>(triangles[t + 1])];
      const std::uint32_t c = vertex[static_cast<std::size_t>(triangles[t + 2])];
      if (mirrored_) {
        mesh_.indices.insert(mesh_.indices.end(), {a, c, b});
      } else {
        mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
      }
    }
  }

  std::uint32_t vertex_on(std::size_t e, std::size_t x, std::size_t y, std::size_t z) {
    const EdgeSlot& slot = kEdgeSlots[e];
    const std::size_t vx = x + static_cast<std::size_t>(slot.dx);
    const std::size_t vy = y + static_cast<std::size_t>(slot.dy);
    const std::size_t vz = z + static_cast<std::size_t>(slot.dz);
    std::vector<std::uint32_t>& map = slot.axis == 2   ? z_mid_
                                      : slot.axis == 0 ? (slot.dz ? x_hi_ : x_lo_)
                                                       : (slot.dz ? y_hi_ : y_lo_);
    std::uint32_t& id = map[vy * n_ + vx];
    if (id != kNoVertex) return id;

    if (mesh_.positions.size() >= kNoVertex)
      throw std::length_error("marching cubes: more than 2^32 - 1 vertices");
    id = static_cast<std::uint32_t>(mesh_.positions.size());
    // Always interpolate from the edge's lower voxel to its upper one, so a crossing gets the same
    // vertex whichever cube creates it.
    const std::size_t stride = slot.axis == 0 ? 1 : slot.axis == 1 ? n_ : slice_;
    const std::size_t a = (vz * n_ + vy) * n_ + vx;
    const std::size_t b = a + stride;
    const float va = grid_.tsdf[a];
    const float vb = grid_.tsdf[b];
    // The edge is cut, so exactly one end is < iso and vb != va.
    const float t = std::clamp((iso_ - va) / (vb - va), 0.0f, 1.0f);

    Eigen::Vector3d p(static_cast<double>(vx) + 0.5, static_cast<double>(vy) + 0.5,
                      static_cast<double>(vz) + 0.5);
    p[slot.axis] += static_cast<double>(t);
    const Eigen::Vector3d world = rotation_ * (p * grid_.voxel_size) + translation_;
    mesh_.positions.emplace_back(static_cast<float>(world.x()), static_cast<float>(world.y()),
                                 static_cast<float>(world.z()));
    if (with_colour_) {
      const std::uint32_t ca = grid_.rgba[a];
      const std::uint32_t cb = grid_.rgba[b];
      mesh_.colours.emplace_back(lerp_channel(ca, cb, 0, t), lerp_channel(ca, cb, 8, t),
                                 lerp_channel(ca, cb, 16, t), lerp_channel(ca, cb, 24, t));
    }
    return id;
  }

  const TsdfGrid& grid_;
  const float iso_;
  const float min_weight_;
  const std::size_t n_;
  const std::size_t slice_;
  std::vector<std::uint8_t> state_lo_, state_hi_;
  std::vector<std::uint32_t> x_lo_, y_lo_, x_hi_, y_hi_, z_mid_;
  const Eigen::Matrix3d rotation_;
  const Eigen::Vector3d translation_;
  const bool mirrored_;
  const bool with_colour_;
  Mesh mesh_;
};

}  // namespace

Mesh marching_cubes(const TsdfGrid& grid, float iso, float min_weight) {
  if (grid.n < 0)
    throw std::invalid_argument(fmt::format("marching cubes: grid size n = {}", grid.n));
  const std::size_t count = grid.count();
  if (grid.tsdf.size() != count || grid.weight.size() != count ||
      (!grid.rgba.empty() && grid.rgba.size() != count)) {
    throw std::invalid_argument(
        fmt::format("marching cubes: an {}^3 grid needs {} values, has tsdf {}, weight {}, rgba {}",
                    grid.n, count, grid.tsdf.size(), grid.weight.size(), grid.rgba.size()));
  }
  if (!(grid.voxel_size > 0))
    throw std::invalid_argument(fmt::format("marching cubes: voxel size {}", grid.voxel_size));
  if (grid.n < 2) return {};
  return Extractor(grid, iso, min_weight).run();
}

}  // namespace slamm
