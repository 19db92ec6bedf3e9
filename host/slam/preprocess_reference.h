// Plain CPU implementations of the preprocess shaders, written to the same definitions
// (shaders/preprocess/*.comp). They are the references the GPU tests compare against and the
// fallback for tools that have no device.
#pragma once

#include <glm/vec4.hpp>

#include <cstdint>
#include <vector>

#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/slam/preprocess_params.h"

namespace slamm::reference {

Image<float> depth_to_metres(const Image<std::uint16_t>& raw, const PreprocessParams& params);
Image<float> bilateral(const Image<float>& depth, const PreprocessParams& params);
Image<float> intensity(const Image<std::uint32_t>& rgba);

struct Level {
  Image<float> depth;
  Image<float> intensity;
};
// One level down: output is floor(w/2) x floor(h/2).
Level pyramid_down(const Level& fine, const PreprocessParams& params);

Image<glm::vec4> vertex_map(const Image<float>& depth, const Intrinsics& k);
Image<glm::vec4> normal_map(const Image<glm::vec4>& vertex, const PreprocessParams& params);

struct PreprocessedLevel {
  Image<float> depth;  // filtered (level 0: bilateral) metres
  Image<float> intensity;
  Image<glm::vec4> vertex;
  Image<glm::vec4> normal;
};
struct Preprocessed {
  Image<float> raw_metres;  // unfiltered metres at full resolution (what fusion uses)
  std::vector<PreprocessedLevel> levels;
};
// The whole stage as the GPU Preprocessor runs it.
Preprocessed preprocess(const Image<std::uint16_t>& raw, const Image<std::uint32_t>& rgba,
                        const Intrinsics& k, const PreprocessParams& params);

}  // namespace slamm::reference
