// The two level-set compute kernels (shaders/levelset), built once per context and shared by
// the LevelSet of every object. Buffers are full images, row-major: phi as float, posteriors as
// vec2 (P_f, P_b), domain and mask as one uint per pixel.
#pragma once

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/kernel.h"
#include "engine/stream.h"
#include "levelset_push.h"

namespace slamm::objects {

class LevelSetKernels {
 public:
  explicit LevelSetKernels(engine::Context& context);

  // Each records one dispatch over push's window (no barrier: the caller orders them).
  // L: one iteration, phi_in -> phi_out.
  void evolve(engine::Stream& s, const gpu::LevelsetPush& push, const engine::Buffer& phi_in,
              const engine::Buffer& posteriors, const engine::Buffer& domain,
              const engine::Buffer& phi_out) const;
  // H: mask = phi <= 0.
  void heaviside(engine::Stream& s, const gpu::LevelsetPush& push, const engine::Buffer& phi,
                 const engine::Buffer& mask) const;

 private:
  engine::Kernel evolve_;
  engine::Kernel heaviside_;
};

}  // namespace slamm::objects
