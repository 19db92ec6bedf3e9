#include "host/slam/preprocessor.h"

#include <fmt/format.h>

#include <cstring>
#include <stdexcept>

#include "host/core/pixel_window.h"

namespace slamm {
namespace {

using engine::Buffer;
using engine::MemoryIntent;

std::uint64_t pixels(const Intrinsics& k) {
  return static_cast<std::uint64_t>(k.width) * static_cast<std::uint64_t>(k.height);
}

Buffer device_buffer(engine::Context& c, std::uint64_t bytes, const std::string& name) {
  return Buffer(c, bytes, MemoryIntent::DeviceLocal, name);
}

}  // namespace

Preprocessor::Preprocessor(engine::Context& context, const Intrinsics& intrinsics,
                           const PreprocessParams& params)
    : capacity_(intrinsics),
      intrinsics_(intrinsics),
      params_(params),
      kernels_(context, params),
      raw_upload_(context, packed_depth_bytes(pixels(intrinsics)), MemoryIntent::Upload, "raw depth upload"),
      rgba_upload_(context, pixels(intrinsics) * 4, MemoryIntent::Upload, "rgba upload"),
      raw_(device_buffer(context, packed_depth_bytes(pixels(intrinsics)), "raw depth")),
      rgba_(device_buffer(context, pixels(intrinsics) * 4, "rgba")),
      raw_metres_(device_buffer(context, pixels(intrinsics) * 4, "depth metres")) {
  validate(params);
  if (intrinsics.width < (1 << (params.levels - 1)) || intrinsics.height < (1 << (params.levels - 1))) {
    throw std::invalid_argument(fmt::format("preprocess: {}x{} is too small for {} pyramid levels",
                                            intrinsics.width, intrinsics.height, params.levels));
  }
  for (int l = 0; l < params.levels; ++l) {
    const Intrinsics k = intrinsics.level(l);
    const std::uint64_t n = pixels(k);
    levels_.push_back({k, device_buffer(context, n * 4, fmt::format("depth L{}", l)),
                       device_buffer(context, n * 4, fmt::format("intensity L{}", l)),
                       device_buffer(context, n * 16, fmt::format("vertex L{}", l)),
                       device_buffer(context, n * 16, fmt::format("normal L{}", l))});
  }
}

void Preprocessor::set_window(const Intrinsics& window) {
  check_window(window, capacity_, "preprocess");
  intrinsics_ = window;
  for (std::size_t l = 0; l < levels_.size(); ++l) levels_[l].intrinsics = window.level(static_cast<int>(l));
}

void Preprocessor::upload(const Image<std::uint16_t>& raw_depth, const Image<std::uint32_t>& rgba) {
  const auto check = [&](int w, int h, const char* what) {
    if (w != intrinsics_.width || h != intrinsics_.height) {
      throw std::invalid_argument(fmt::format("preprocess: {} is {}x{}, the camera is {}x{}", what,
                                              w, h, intrinsics_.width, intrinsics_.height));
    }
  };
  check(raw_depth.width, raw_depth.height, "depth");
  check(rgba.width, rgba.height, "colour");
  std::memcpy(raw_upload_.mapped().data(), raw_depth.pixels.data(), raw_depth.size() * 2);
  std::memcpy(rgba_upload_.mapped().data(), rgba.pixels.data(), rgba.size() * 4);
  raw_upload_.flush();
  rgba_upload_.flush();
}

void Preprocessor::record_metric(engine::Stream& s) const {
  const auto& k0 = levels_[0].intrinsics;
  const auto push0 = make_push(params_, k0);
  s.time("upload", [&] {
    s.copy(raw_upload_, raw_, packed_depth_bytes(pixels(k0)));
    s.copy(rgba_upload_, rgba_, pixels(k0) * 4);
  });
  s.barrier();
  s.time("depth_to_metres", [&] { kernels_.depth_to_metres(s, push0, raw_, raw_metres_); });
  s.time("intensity", [&] { kernels_.intensity(s, push0, rgba_, levels_[0].intensity); });
  s.barrier();
}

void Preprocessor::record(engine::Stream& s) const {
  record_metric(s);
  const auto push0 = make_push(params_, levels_[0].intrinsics);
  s.time("bilateral", [&] { kernels_.bilateral(s, push0, raw_metres_, levels_[0].depth); });
  s.barrier();
  for (std::size_t l = 1; l < levels_.size(); ++l) {
    const auto& fine = levels_[l - 1];
    const auto& coarse = levels_[l];
    const auto push = make_push(params_, coarse.intrinsics, fine.intrinsics.width, fine.intrinsics.height);
    s.time("pyramid_down", [&] {
      kernels_.pyramid_down(s, push, fine.depth, fine.intensity, coarse.depth, coarse.intensity);
    });
    s.barrier();
  }
  // Vertex and normal maps of all levels read only the levels' depth: one barrier after them all.
  for (const auto& level : levels_) {
    const auto push = make_push(params_, level.intrinsics);
    s.time("vertex_map", [&] { kernels_.vertex_map(s, push, level.depth, level.vertex); });
    s.time("normal_map", [&] { kernels_.normal_map(s, push, level.depth, level.normal); });
  }
  s.barrier();
}

TrackingPyramid Preprocessor::tracking() const {
  TrackingPyramid p;
  for (std::size_t l = 0; l < p.size(); ++l) {
    const PyramidLevel& level = levels_.at(l);
    p[l] = {&level.vertex, &level.normal, &level.intensity, level.intrinsics};
  }
  return p;
}

}  // namespace slamm
