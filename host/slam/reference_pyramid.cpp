#include "host/slam/reference_pyramid.h"

#include <fmt/format.h>

#include <stdexcept>

#include "host/core/pixel_window.h"

namespace slamm {
namespace {

engine::Buffer level_buffer(engine::Context& c, const Intrinsics& k, std::uint64_t bytes_per_pixel,
                            const std::string& name) {
  const auto pixels = static_cast<std::uint64_t>(k.width) * static_cast<std::uint64_t>(k.height);
  return engine::Buffer(c, pixels * bytes_per_pixel, engine::MemoryIntent::DeviceLocal, name);
}

}  // namespace

ReferencePyramid::ReferencePyramid(engine::Context& context, const Intrinsics& level0,
                                   const PreprocessParams& params)
    : params_(params), kernels_(context), capacity_(level0), cast_(context, level0) {
  validate(params);
  if (params.levels != 3) {
    throw std::invalid_argument(fmt::format("reference pyramid: E tracks over 3 levels, not {}", params.levels));
  }
  for (int l = 1; l < params.levels; ++l) {
    const Intrinsics k = level0.level(l);
    coarse_.push_back({k, level_buffer(context, k, 4, fmt::format("reference depth L{}", l)),
                       level_buffer(context, k, 4, fmt::format("reference intensity L{}", l)),
                       level_buffer(context, k, 16, fmt::format("reference vertex L{}", l)),
                       level_buffer(context, k, 16, fmt::format("reference normal L{}", l))});
  }
}

void ReferencePyramid::set_window(const Intrinsics& window) {
  check_window(window, capacity_, "reference pyramid");
  cast_.intrinsics = window;
  for (std::size_t l = 0; l < coarse_.size(); ++l) coarse_[l].intrinsics = window.level(static_cast<int>(l) + 1);
}

void ReferencePyramid::record(engine::Stream& s, const Raycaster& raycaster, const TsdfVolume& volume,
                              const Pose& world_from_camera, ViewRange range) const {
  raycaster.record(s, volume, cast_, world_from_camera, range);  // ends with a barrier
  s.time("raycast_pyramid", [&] {
    const engine::Buffer* fine_depth = &cast_.depth;
    const engine::Buffer* fine_intensity = &cast_.intensity;
    Intrinsics fine = cast_.intrinsics;
    for (const auto& level : coarse_) {
      const auto push = make_push(params_, level.intrinsics, fine.width, fine.height);
      kernels_.pyramid_down(s, push, *fine_depth, *fine_intensity, level.depth, level.intensity);
      s.barrier();
      fine_depth = &level.depth;
      fine_intensity = &level.intensity;
      fine = level.intrinsics;
    }
    for (const auto& level : coarse_) {
      kernels_.vertex_map(s, make_push(params_, level.intrinsics), level.depth, level.vertex);
    }
    s.barrier();
    for (const auto& level : coarse_) {
      kernels_.normal_map(s, make_push(params_, level.intrinsics), level.vertex, level.normal);
    }
    s.barrier();
  });
}

TrackingPyramid ReferencePyramid::tracking() const {
  TrackingPyramid p;
  p[0] = {&cast_.vertex, &cast_.normal, &cast_.intensity, cast_.intrinsics};
  for (std::size_t l = 1; l < p.size(); ++l) {
    const auto& level = coarse_[l - 1];
    p[l] = {&level.vertex, &level.normal, &level.intensity, level.intrinsics};
  }
  return p;
}

}  // namespace slamm
