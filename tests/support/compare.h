// Element-wise comparison of a GPU result with its CPU reference, reporting how many elements
// differ and the first one, instead of one assertion per pixel.
#pragma once

#include <gtest/gtest.h>
#include <glm/vec4.hpp>

#include <cmath>
#include <sstream>

#include "host/core/image.h"

namespace slamm::test {

struct Tolerance {
  float abs = 0.0f;
  float rel = 0.0f;
  bool near(float a, float b) const {
    if (std::isnan(a) || std::isnan(b)) return false;
    return std::abs(a - b) <= abs + rel * std::abs(b);
  }
};

// `allowed` lets a caller accept a documented ambiguity (e.g. a normal's sign when the surface
// is seen exactly edge-on); max_bad_fraction tolerates a stated share of threshold flips.
template <class T, class Near>
::testing::AssertionResult images_match(const Image<T>& gpu, const Image<T>& cpu, Near near,
                                        double max_bad_fraction = 0.0) {
  if (gpu.width != cpu.width || gpu.height != cpu.height) {
    return ::testing::AssertionFailure() << "size " << gpu.width << "x" << gpu.height << " vs "
                                         << cpu.width << "x" << cpu.height;
  }
  std::size_t bad = 0;
  std::ostringstream first;
  for (int y = 0; y < cpu.height; ++y) {
    for (int x = 0; x < cpu.width; ++x) {
      if (near(gpu.at(x, y), cpu.at(x, y))) continue;
      if (bad++ == 0) first << "first at (" << x << ", " << y << ")";
    }
  }
  const double fraction = static_cast<double>(bad) / static_cast<double>(cpu.size());
  if (fraction <= max_bad_fraction) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << bad << " of " << cpu.size() << " elements differ ("
                                       << 100.0 * fraction << " %), " << first.str();
}

inline auto scalar_near(Tolerance t) {
  return [t](float a, float b) { return t.near(a, b); };
}

inline auto vec4_near(Tolerance t) {
  return [t](const glm::vec4& a, const glm::vec4& b) {
    return t.near(a.x, b.x) && t.near(a.y, b.y) && t.near(a.z, b.z) && t.near(a.w, b.w);
  };
}

}  // namespace slamm::test
