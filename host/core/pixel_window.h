// A rectangle of a camera's image, and the camera that sees just that rectangle: the same
// focal lengths with the principal point moved by the window's corner. An object that covers
// 3 % of the image is tracked and fused in a window around it, at 3 % of the full image's cost,
// by the very kernels that process whole frames: they read the image size from the intrinsics.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <stdexcept>

#include "host/core/image.h"
#include "host/core/intrinsics.h"

namespace slamm {

struct PixelWindow {
  int x = 0, y = 0, width = 0, height = 0;
  bool empty() const noexcept { return width <= 0 || height <= 0; }
  friend bool operator==(const PixelWindow&, const PixelWindow&) = default;
};

inline PixelWindow full_window(const Intrinsics& k) { return {0, 0, k.width, k.height}; }

// The camera of the window's pixels (window pixel (u, v) is image pixel (x + u, y + v)).
inline Intrinsics in_window(const Intrinsics& k, const PixelWindow& w) {
  Intrinsics out = k;
  out.cx -= static_cast<float>(w.x);
  out.cy -= static_cast<float>(w.y);
  out.width = w.width;
  out.height = w.height;
  return out;
}

// The window around the pixel box [x0, x1] x [y0, y1] grown by `margin` pixels, its corner and
// size multiples of `align` (pyramid levels then halve exactly), inside the image. Empty when
// the box misses the image.
inline PixelWindow aligned_window(double x0, double y0, double x1, double y1, int margin, int align,
                                  const Intrinsics& k) {
  const auto down = [&](double v, int limit) {
    return std::clamp(static_cast<int>(std::floor((v - margin) / align)) * align, 0, limit);
  };
  const auto up = [&](double v, int limit) {
    return std::clamp(static_cast<int>(std::ceil((v + margin + 1) / align)) * align, 0, limit);
  };
  // The image's own size need not be a multiple of `align`: the window stops at the last whole step.
  const int right = k.width / align * align, bottom = k.height / align * align;
  PixelWindow w;
  w.x = down(x0, right);
  w.y = down(y0, bottom);
  w.width = up(x1, right) - w.x;
  w.height = up(y1, bottom) - w.y;
  if (w.empty()) return {};
  return w;
}

// Buffers made for `capacity` hold any window of the same camera that is no larger.
inline void check_window(const Intrinsics& window, const Intrinsics& capacity, const char* what) {
  if (window.width > capacity.width || window.height > capacity.height || window.width <= 0 || window.height <= 0) {
    throw std::invalid_argument(fmt::format("{}: a {}x{} window does not fit buffers made for {}x{}", what,
                                            window.width, window.height, capacity.width, capacity.height));
  }
}

template <class T>
Image<T> crop(const Image<T>& image, const PixelWindow& w) {
  Image<T> out(w.width, w.height);
  for (int y = 0; y < w.height; ++y) {
    std::memcpy(&out.at(0, y), &image.at(w.x, w.y + y), sizeof(T) * static_cast<std::size_t>(w.width));
  }
  return out;
}

}  // namespace slamm
