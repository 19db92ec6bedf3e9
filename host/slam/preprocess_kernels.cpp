#include "host/slam/preprocess_kernels.h"

#include "slamm_shaders/registry.h"

namespace slamm {
namespace {

using engine::BindingType;

// 16x8 = 128 invocations: a multiple of every subgroup size in use (8 on lavapipe, 32 on NVIDIA).
engine::KernelDesc desc(const engine::SpirvCode& code, std::size_t buffers) {
  return {&code, std::vector<BindingType>(buffers, BindingType::StorageBuffer),
          sizeof(gpu::PreprocessPush), {16, 8, 1}, {}};
}

}  // namespace

PreprocessKernels::PreprocessKernels(engine::Context& context)
    : depth_to_metres_(context, desc(shaders::preprocess_depth_to_metres, 2)),
      bilateral_(context, desc(shaders::preprocess_bilateral, 2)),
      intensity_(context, desc(shaders::preprocess_intensity, 2)),
      pyramid_down_(context, desc(shaders::preprocess_pyramid_down, 4)),
      vertex_map_(context, desc(shaders::preprocess_vertex_map, 2)),
      normal_map_(context, desc(shaders::preprocess_normal_map, 2)) {}

void PreprocessKernels::depth_to_metres(engine::Stream& s, const gpu::PreprocessPush& push,
                                        const engine::Buffer& raw, const engine::Buffer& depth) const {
  s.dispatch_2d(depth_to_metres_, {raw, depth}, push, push.size.x, push.size.y);
}

void PreprocessKernels::bilateral(engine::Stream& s, const gpu::PreprocessPush& push,
                                  const engine::Buffer& depth, const engine::Buffer& filtered) const {
  s.dispatch_2d(bilateral_, {depth, filtered}, push, (push.size.x + SLAMM_BILATERAL_RUN - 1) / SLAMM_BILATERAL_RUN,
                push.size.y);
}

void PreprocessKernels::intensity(engine::Stream& s, const gpu::PreprocessPush& push,
                                  const engine::Buffer& rgba, const engine::Buffer& intensity) const {
  s.dispatch_2d(intensity_, {rgba, intensity}, push, push.size.x, push.size.y);
}

void PreprocessKernels::pyramid_down(engine::Stream& s, const gpu::PreprocessPush& push,
                                     const engine::Buffer& fine_depth,
                                     const engine::Buffer& fine_intensity,
                                     const engine::Buffer& coarse_depth,
                                     const engine::Buffer& coarse_intensity) const {
  s.dispatch_2d(pyramid_down_, {fine_depth, fine_intensity, coarse_depth, coarse_intensity}, push,
                push.size.x, push.size.y);
}

void PreprocessKernels::vertex_map(engine::Stream& s, const gpu::PreprocessPush& push,
                                   const engine::Buffer& depth, const engine::Buffer& vertex) const {
  s.dispatch_2d(vertex_map_, {depth, vertex}, push, push.size.x, push.size.y);
}

void PreprocessKernels::normal_map(engine::Stream& s, const gpu::PreprocessPush& push,
                                   const engine::Buffer& depth, const engine::Buffer& normal) const {
  s.dispatch_2d(normal_map_, {depth, normal}, push, push.size.x, push.size.y);
}

}  // namespace slamm
