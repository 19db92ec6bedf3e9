// Compiles as C++ and as GLSL, so the structs shared by host and shaders are written once.
//
// Rules for shared structs (std430/push-constant layout): use only 4-byte scalars (float, int,
// uint), vec2/uvec2/ivec2 and vec4/uvec4; never vec3 (16-byte aligned in GLSL, 12 in C++);
// order members so that every member sits at its natural GLSL alignment; after each struct,
// assert its offsets and size with SLAMM_CHECK_OFFSET/SLAMM_CHECK_SIZE. The C++ compiler checks
// those asserts; the shared_layout test checks the same numbers against the SPIR-V of every
// embedded shader, so a mismatch in either language fails.
#ifndef SLAMM_SHARED_H
#define SLAMM_SHARED_H

#ifdef __cplusplus
#include <cstddef>
#include <cstdint>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace slamm::gpu {
using uint = std::uint32_t;
using vec2 = glm::vec2;
using vec4 = glm::vec4;
using uvec2 = glm::uvec2;
using ivec2 = glm::ivec2;
using uvec4 = glm::uvec4;
}  // namespace slamm::gpu
#define SLAMM_GPU_BEGIN namespace slamm::gpu {
#define SLAMM_GPU_END }
#define SLAMM_CHECK_OFFSET(S, member, offset) \
  static_assert(offsetof(S, member) == (offset), #S "." #member " is not at offset " #offset)
#define SLAMM_CHECK_SIZE(S, size) static_assert(sizeof(S) == (size), #S " is not " #size " bytes")
#else
#define SLAMM_GPU_BEGIN
#define SLAMM_GPU_END
#define SLAMM_CHECK_OFFSET(S, member, offset)
#define SLAMM_CHECK_SIZE(S, size)
#endif

#endif  // SLAMM_SHARED_H
