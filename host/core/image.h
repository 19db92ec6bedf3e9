// A dense row-major host image. The pixel types the pipeline uses: std::uint16_t raw depth,
// float metres/intensity, std::uint32_t RGBA8 (R in the low byte, as the GPU unpacks it),
// glm::vec4 vertex and normal maps (w = 1 valid, all 0 invalid).
#pragma once

#include <cstddef>
#include <vector>

namespace slamm {

template <class T>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T> pixels;

  Image() = default;
  Image(int w, int h, T fill = T{})
      : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}

  std::size_t size() const noexcept { return pixels.size(); }
  std::size_t index(int x, int y) const noexcept {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  }
  T& at(int x, int y) noexcept { return pixels[index(x, y)]; }
  const T& at(int x, int y) const noexcept { return pixels[index(x, y)]; }
};

}  // namespace slamm
