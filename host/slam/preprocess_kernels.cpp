#include "host/slam/preprocess_kernels.h"

#include "engine/texel_view.h"
#include "slamm_shaders/registry.h"

namespace slamm {
namespace {

constexpr VkFormat kFloat = VK_FORMAT_R32_SFLOAT, kWord = VK_FORMAT_R32_UINT;

// 16x8 = 128 invocations: a multiple of every subgroup size in use (8 on lavapipe, 32 on NVIDIA).
engine::KernelDesc desc(const engine::SpirvCode& code, std::size_t inputs, std::size_t outputs,
                        std::vector<engine::SpecConstant> constants = {}) {
  return {&code, engine::texel_inputs(inputs, outputs), sizeof(gpu::PreprocessPush), {16, 8, 1}, std::move(constants)};
}

}  // namespace

PreprocessKernels::PreprocessKernels(engine::Context& context, const PreprocessParams& params)
    : depth_to_metres_(context, desc(shaders::preprocess_depth_to_metres, 1, 1)),
      bilateral_(context, desc(shaders::preprocess_bilateral, 1, 1,
                               {engine::SpecConstant::i32(3, params.radius),
                                engine::SpecConstant::u32(4, params.sparse ? 1u : 0u)})),
      intensity_(context, desc(shaders::preprocess_intensity, 1, 1)),
      pyramid_down_(context, desc(shaders::preprocess_pyramid_down, 2, 2)),
      vertex_map_(context, desc(shaders::preprocess_vertex_map, 1, 1)),
      normal_map_(context, desc(shaders::preprocess_normal_map, 1, 1)) {}

void PreprocessKernels::depth_to_metres(engine::Stream& s, const gpu::PreprocessPush& push,
                                        const engine::Buffer& raw, const engine::Buffer& depth) const {
  s.dispatch_2d(depth_to_metres_, {raw.texels(kWord), depth}, push, push.size.x, push.size.y);
}

void PreprocessKernels::bilateral(engine::Stream& s, const gpu::PreprocessPush& push,
                                  const engine::Buffer& depth, const engine::Buffer& filtered) const {
  s.dispatch_2d(bilateral_, {depth.texels(kFloat), filtered}, push, (push.size.x + SLAMM_BILATERAL_RUN - 1) / SLAMM_BILATERAL_RUN,
                push.size.y);
}

void PreprocessKernels::intensity(engine::Stream& s, const gpu::PreprocessPush& push,
                                  const engine::Buffer& rgba, const engine::Buffer& intensity) const {
  s.dispatch_2d(intensity_, {rgba.texels(kWord), intensity}, push, push.size.x, push.size.y);
}

void PreprocessKernels::pyramid_down(engine::Stream& s, const gpu::PreprocessPush& push,
                                     const engine::Buffer& fine_depth,
                                     const engine::Buffer& fine_intensity,
                                     const engine::Buffer& coarse_depth,
                                     const engine::Buffer& coarse_intensity) const {
  s.dispatch_2d(pyramid_down_, {fine_depth.texels(kFloat), fine_intensity.texels(kFloat), coarse_depth, coarse_intensity}, push,
                push.size.x, push.size.y);
}

void PreprocessKernels::vertex_map(engine::Stream& s, const gpu::PreprocessPush& push,
                                   const engine::Buffer& depth, const engine::Buffer& vertex) const {
  s.dispatch_2d(vertex_map_, {depth.texels(kFloat), vertex}, push, push.size.x, push.size.y);
}

void PreprocessKernels::normal_map(engine::Stream& s, const gpu::PreprocessPush& push,
                                   const engine::Buffer& depth, const engine::Buffer& normal) const {
  s.dispatch_2d(normal_map_, {depth.texels(kFloat), normal}, push, push.size.x, push.size.y);
}

}  // namespace slamm
