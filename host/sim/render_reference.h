// CPU reference of the simulated head camera (shaders/sim/render.comp) for single pixels, in
// double precision: the nearest entry of the pixel's ray into the world's shapes (each solved
// by the textbook quadratic or slab test rather than the shader's closest-approach form, so the
// two are not the same code), its depth, mask id, normal and shaded colour.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "host/core/intrinsics.h"
#include "host/sim/render_world.h"

namespace slamm::reference {

struct SimPixel {
  bool hit = false;
  double depth = 0;  // camera z, metres (0 = miss)
  std::uint32_t id = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // outward, world frame
  double cos_view = 0;                               // |normal . view ray|
  Eigen::Vector3d srgb = Eigen::Vector3d::Zero();    // shaded colour in [0, 1] (miss: black)
};

// The ray through pixel (x, y) (pixel centres at integers, as the shader's).
SimPixel render_pixel(const RenderWorld& world, const Intrinsics& k,
                      const sim::Pose& T_world_camera, double x, double y);

}  // namespace slamm::reference
