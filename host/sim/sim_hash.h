// The C++ twin of shaders/include/sim_hash.glsl (bit for bit): stateless hashes that make the
// simulated camera's random choices (noise textures, depth noise) a function of coordinates and
// the scene seed.
#pragma once

#include <cstdint>

namespace slamm::sim_hash {

constexpr std::uint32_t hash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

constexpr std::uint32_t hash4(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  return hash(a ^ hash(b ^ hash(c ^ hash(d))));
}

// Uniform in [0, 1) from the top 24 bits.
constexpr double unit(std::uint32_t h) { return static_cast<double>(h >> 8) * (1.0 / 16777216.0); }

// The 32-bit seed of the noise textures from the scene's 64-bit seed.
constexpr std::uint32_t texture_seed(std::uint64_t seed) {
  return hash(static_cast<std::uint32_t>(seed) ^ hash(static_cast<std::uint32_t>(seed >> 32)));
}

}  // namespace slamm::sim_hash
