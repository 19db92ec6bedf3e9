// Push constants of the engine's self-test kernels (shaders/test/*.comp).
#ifndef SLAMM_ENGINE_TEST_PUSH_H
#define SLAMM_ENGINE_TEST_PUSH_H

#include "slamm_shared.h"

SLAMM_GPU_BEGIN

// test/affine.comp and test/texel_affine.comp: out[i] = scale * in[i] + offset (offset is a
// specialization constant).
struct AffinePush {
  float scale;
  uint count;
};
SLAMM_CHECK_OFFSET(AffinePush, scale, 0);
SLAMM_CHECK_OFFSET(AffinePush, count, 4);
SLAMM_CHECK_SIZE(AffinePush, 8);

// test/address_rewrite.comp: words[i] = words[i] * 3 + 1 through a buffer device address.
struct AddressPush {
  uvec2 address;  // 64-bit device address as (low, high)
  uint count;     // number of 32-bit words
  uint pad;
};
SLAMM_CHECK_OFFSET(AddressPush, address, 0);
SLAMM_CHECK_OFFSET(AddressPush, count, 8);
SLAMM_CHECK_SIZE(AddressPush, 16);

SLAMM_GPU_END

#endif  // SLAMM_ENGINE_TEST_PUSH_H
