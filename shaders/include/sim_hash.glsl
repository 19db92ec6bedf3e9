// Stateless random numbers for the simulated camera: every value is a hash of its coordinates
// (pixel, frame, seed, which draw), so a frame is reproducible from the scene seed alone and no
// host RNG runs per pixel. host/sim/sim_hash.h mirrors these functions bit for bit.
#ifndef SLAMM_SIM_HASH_GLSL
#define SLAMM_SIM_HASH_GLSL

// "lowbias32" (Chris Wellons' hash-prospector): a full-avalanche 32-bit integer hash.
uint sim_hash(uint x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

uint sim_hash4(uint a, uint b, uint c, uint d) {
  return sim_hash(a ^ sim_hash(b ^ sim_hash(c ^ sim_hash(d))));
}

// Uniform in [0, 1) from the top 24 bits (exactly representable in a float).
float sim_unit(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }

#endif
