// Proves that the structs of shaders/include/*.h have the same layout in C++ and in GLSL: the
// C++ side is pinned by the headers' static_asserts; this test reads the member offsets that
// glslang wrote into the SPIR-V of every embedded shader (OpMemberDecorate ... Offset) and
// compares them with offsetof() of the C++ structs. A shared struct used by no shader, or a
// member missing from the table below, fails too, so the check cannot pass vacuously.
#include <gtest/gtest.h>

#include <cstddef>
#include <map>
#include <set>
#include <string>

#include "engine_test_push.h"
#include "levelset_push.h"
#include "motion_push.h"
#include "preprocess_push.h"
#include "slamm_shaders/registry.h"

namespace slamm {
namespace {

struct Member {
  const char* structure;
  const char* member;
  std::size_t offset;
};

#define SLAMM_MEMBER(S, m) Member{#S, #m, offsetof(gpu::S, m)}
const Member kShared[] = {
    SLAMM_MEMBER(PreprocessPush, intrinsics),  SLAMM_MEMBER(PreprocessPush, size),
    SLAMM_MEMBER(PreprocessPush, input_size),  SLAMM_MEMBER(PreprocessPush, depth_scale),
    SLAMM_MEMBER(PreprocessPush, min_depth),   SLAMM_MEMBER(PreprocessPush, max_depth),
    SLAMM_MEMBER(PreprocessPush, sigma_space), SLAMM_MEMBER(PreprocessPush, sigma_range),
    SLAMM_MEMBER(PreprocessPush, depth_jump),
    SLAMM_MEMBER(PreprocessPush, normal_jump_ratio),
    SLAMM_MEMBER(AffinePush, scale),           SLAMM_MEMBER(AffinePush, count),
    SLAMM_MEMBER(AddressPush, address),        SLAMM_MEMBER(AddressPush, count),
    SLAMM_MEMBER(AddressPush, pad),
    SLAMM_MEMBER(MotionPush, size),            SLAMM_MEMBER(MotionPush, min_depth_diff),
    SLAMM_MEMBER(MotionPush, noise_z2),        SLAMM_MEMBER(MotionPush, intensity_diff),
    SLAMM_MEMBER(MotionPush, flags),
    SLAMM_MEMBER(LevelsetPush, size),          SLAMM_MEMBER(LevelsetPush, roi_origin),
    SLAMM_MEMBER(LevelsetPush, roi_size),      SLAMM_MEMBER(LevelsetPush, time_step),
    SLAMM_MEMBER(LevelsetPush, epsilon),       SLAMM_MEMBER(LevelsetPush, data_weight),
    SLAMM_MEMBER(LevelsetPush, distance_weight), SLAMM_MEMBER(LevelsetPush, curvature_weight),
    SLAMM_MEMBER(LevelsetPush, min_gradient),
};
#undef SLAMM_MEMBER

// struct name -> member name -> byte offset, for every named struct type of one module.
using Layouts = std::map<std::string, std::map<std::string, std::uint32_t>>;

std::string literal_string(const std::uint32_t* words, std::size_t count) {
  return std::string(reinterpret_cast<const char*>(words), strnlen(reinterpret_cast<const char*>(words), count * 4));
}

Layouts read_layouts(const engine::SpirvCode& code) {
  constexpr std::uint32_t kOpName = 5, kOpMemberName = 6, kOpMemberDecorate = 72, kOffset = 35;
  std::map<std::uint32_t, std::string> type_names;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::string> member_names;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> offsets;
  EXPECT_EQ(code.words[0], 0x07230203u) << code.name << ": not SPIR-V";
  for (std::size_t i = 5; i < code.word_count;) {
    const std::uint32_t count = code.words[i] >> 16, op = code.words[i] & 0xffffu;
    const std::uint32_t* w = code.words + i;
    if (count == 0) break;
    if (op == kOpName) type_names[w[1]] = literal_string(w + 2, count - 2);
    if (op == kOpMemberName) member_names[{w[1], w[2]}] = literal_string(w + 3, count - 3);
    if (op == kOpMemberDecorate && w[3] == kOffset) offsets[{w[1], w[2]}] = w[4];
    i += count;
  }
  Layouts layouts;
  for (const auto& [key, offset] : offsets) {
    const auto type = type_names.find(key.first);
    const auto member = member_names.find(key);
    if (type == type_names.end() || member == member_names.end()) continue;
    layouts[type->second][member->second] = offset;
  }
  return layouts;
}

TEST(SharedLayout, GlslOffsetsMatchCppOffsetsInEveryShader) {
  std::set<std::string> shared;
  for (const auto& m : kShared) shared.insert(m.structure);
  std::set<std::string> seen;
  for (const auto* code : shaders::kAll) {
    for (const auto& [structure, members] : read_layouts(*code)) {
      if (!shared.count(structure)) continue;
      seen.insert(structure);
      for (const auto& [member, offset] : members) {
        const auto it = std::find_if(std::begin(kShared), std::end(kShared), [&](const Member& m) {
          return structure == m.structure && member == m.member;
        });
        ASSERT_NE(it, std::end(kShared)) << code->name << ": " << structure << "." << member
                                         << " is not in this test's table";
        EXPECT_EQ(offset, it->offset) << code->name << ": " << structure << "." << member
                                      << " is at " << offset << " in GLSL, " << it->offset << " in C++";
      }
      const auto expected = std::count_if(std::begin(kShared), std::end(kShared),
                                          [&](const Member& m) { return structure == m.structure; });
      EXPECT_EQ(static_cast<std::ptrdiff_t>(members.size()), expected)
          << code->name << ": " << structure << " has a different member count in GLSL";
    }
  }
  EXPECT_EQ(seen, shared) << "every shared struct must be used by at least one shader";
}

TEST(SharedLayout, EveryEmbeddedShaderIsValidSpirv) {
  ASSERT_GT(std::size(shaders::kAll), 0u);
  for (const auto* code : shaders::kAll) {
    ASSERT_GT(code->word_count, 5u) << code->name;
    EXPECT_EQ(code->words[0], 0x07230203u) << code->name;
    EXPECT_GE(code->words[1], 0x00010500u) << code->name << ": expected SPIR-V 1.5 (Vulkan 1.2)";
  }
}

}  // namespace
}  // namespace slamm
