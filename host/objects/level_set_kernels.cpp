#include "host/objects/level_set_kernels.h"

#include "engine/texel_view.h"
#include "slamm_shaders/registry.h"

namespace slamm::objects {
namespace {

// 16x8 = 128 invocations, a multiple of every subgroup size in use, as the preprocess kernels.
engine::KernelDesc desc(const engine::SpirvCode& code, std::size_t inputs, std::size_t outputs) {
  return {&code, engine::texel_inputs(inputs, outputs), sizeof(gpu::LevelsetPush), {16, 8, 1}, {}};
}

}  // namespace

LevelSetKernels::LevelSetKernels(engine::Context& context)
    : evolve_(context, desc(shaders::levelset_levelset_evolve, 3, 1)),
      heaviside_(context, desc(shaders::levelset_levelset_heaviside, 1, 1)) {}

void LevelSetKernels::evolve(engine::Stream& s, const gpu::LevelsetPush& push,
                             const engine::Buffer& phi_in, const engine::Buffer& posteriors,
                             const engine::Buffer& domain, const engine::Buffer& phi_out) const {
  s.dispatch_2d(evolve_, {phi_in.texels(VK_FORMAT_R32_SFLOAT), posteriors.texels(VK_FORMAT_R32_SFLOAT),
                               domain.texels(VK_FORMAT_R32_UINT), phi_out}, push, push.roi_size.x,
                push.roi_size.y);
}

void LevelSetKernels::heaviside(engine::Stream& s, const gpu::LevelsetPush& push,
                                const engine::Buffer& phi, const engine::Buffer& mask) const {
  s.dispatch_2d(heaviside_, {phi.texels(VK_FORMAT_R32_SFLOAT), mask}, push, push.roi_size.x, push.roi_size.y);
}

}  // namespace slamm::objects
