// A SPIR-V module embedded in the binary at build time (see cmake/SlammShaders.cmake).
#pragma once

#include <cstddef>
#include <cstdint>

namespace slamm::engine {

struct SpirvCode {
  const std::uint32_t* words;
  std::size_t word_count;
  const char* name;  // source path relative to shaders/, for error messages and timings
};

}  // namespace slamm::engine
