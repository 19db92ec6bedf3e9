# Script mode: turn one SPIR-V binary (SPV) into a C++ source (OUT) that defines
# slamm::shaders::SYMBOL as an engine::SpirvCode over a word array.
file(READ ${SPV} hex HEX)
string(LENGTH "${hex}" nchars)
math(EXPR rem "${nchars} % 8")
if(NOT rem EQUAL 0 OR nchars EQUAL 0)
  message(FATAL_ERROR "${SPV}: not a whole number of 32-bit SPIR-V words")
endif()
# SPIR-V words are little-endian in the file; regroup each 4-byte run as one 0x........ literal.
string(REGEX REPLACE "(..)(..)(..)(..)" "0x\\4\\3\\2\\1u," words "${hex}")
string(REGEX REPLACE "(([^,]*,){8})" "\\1\n  " words "${words}")
math(EXPR nwords "${nchars} / 8")
file(WRITE ${OUT}.tmp
"// Generated from ${SOURCE} by cmake/EmbedSpirv.cmake. Do not edit.
#include \"slamm_shaders/registry.h\"

namespace slamm::shaders {
namespace {
const std::uint32_t kWords[${nwords}] = {
  ${words}
};
}  // namespace
const engine::SpirvCode ${SYMBOL}{kWords, ${nwords}, \"${SOURCE}\"};
}  // namespace slamm::shaders
")
file(RENAME ${OUT}.tmp ${OUT})
