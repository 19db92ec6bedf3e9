// A procedural RGB-D frame (a table plane with boxes and a back wall, textured), for the
// benchmark and demos when no data set is given. Deterministic for a seed.
#pragma once

#include <cstdint>

#include "host/core/image.h"
#include "host/core/intrinsics.h"

namespace slamm {

struct SyntheticFrame {
  Intrinsics intrinsics;
  Image<std::uint16_t> depth;  // millimetres
  Image<std::uint32_t> rgba;
};

// 640x480 Kinect-like K by default; `dropout` is the share of depth pixels reading 0.
SyntheticFrame make_synthetic_frame(std::uint32_t seed, int width = 640, int height = 480, float dropout = 0.02f);

}  // namespace slamm
