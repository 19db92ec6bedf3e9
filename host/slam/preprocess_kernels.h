// The six preprocess compute kernels, each recordable on its own (the GPU tests drive them one
// by one against the CPU reference) and composed by Preprocessor into the whole stage.
// Image buffers are row-major: raw depth as packed uint16 pairs, RGBA8 as one uint per pixel,
// depth and intensity as float, vertex and normal maps as vec4.
#pragma once

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/kernel.h"
#include "engine/stream.h"
#include "host/slam/preprocess_params.h"
#include "preprocess_push.h"

namespace slamm {

class PreprocessKernels {
 public:
  // The bilateral's half window and params.sparse are compiled into its kernel (bilateral.comp
  // says why); the other kernels read their parameters from the push constants.
  PreprocessKernels(engine::Context& context, const PreprocessParams& params);

  // Each records one dispatch over push.size (no barrier: the caller orders stages).
  void depth_to_metres(engine::Stream& s, const gpu::PreprocessPush& push,
                       const engine::Buffer& raw, const engine::Buffer& depth) const;
  void bilateral(engine::Stream& s, const gpu::PreprocessPush& push, const engine::Buffer& depth,
                 const engine::Buffer& filtered) const;
  void intensity(engine::Stream& s, const gpu::PreprocessPush& push, const engine::Buffer& rgba,
                 const engine::Buffer& intensity) const;
  // push.size is the coarse level, push.input_size the fine one.
  void pyramid_down(engine::Stream& s, const gpu::PreprocessPush& push,
                    const engine::Buffer& fine_depth, const engine::Buffer& fine_intensity,
                    const engine::Buffer& coarse_depth, const engine::Buffer& coarse_intensity) const;
  void vertex_map(engine::Stream& s, const gpu::PreprocessPush& push, const engine::Buffer& depth,
                  const engine::Buffer& vertex) const;
  // From the depth the vertex map is made of (shaders/preprocess/normal_map.comp says why not
  // from the vertex map), so it needs no barrier after vertex_map.
  void normal_map(engine::Stream& s, const gpu::PreprocessPush& push, const engine::Buffer& depth,
                  const engine::Buffer& normal) const;

 private:
  engine::Kernel depth_to_metres_;
  engine::Kernel bilateral_;
  engine::Kernel intensity_;
  engine::Kernel pyramid_down_;
  engine::Kernel vertex_map_;
  engine::Kernel normal_map_;
};

}  // namespace slamm
