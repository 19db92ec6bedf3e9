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
    : params_(params), kernels_(context, params), context_(context), capacity_(level0), window_(level0) {
  validate(params);
  if (params.levels != 3) {
    throw std::invalid_argument(fmt::format("reference pyramid: E tracks over 3 levels, not {}", params.levels));
  }
  casts_.reserve(static_cast<std::size_t>(params.levels));  // tracking() points into it
  casts_.emplace_back(context, level0);
  for (int l = 1; l < params.levels; ++l) {
    const Intrinsics k = level0.level(l);
    derived_.push_back({k, level_buffer(context, k, 4, fmt::format("reference depth L{}", l)),
                        level_buffer(context, k, 4, fmt::format("reference intensity L{}", l)),
                        level_buffer(context, k, 16, fmt::format("reference vertex L{}", l)),
                        level_buffer(context, k, 16, fmt::format("reference normal L{}", l))});
  }
}

void ReferencePyramid::set_window(const Intrinsics& window) {
  check_window(window, capacity_, "reference pyramid");
  window_ = window;
  for (std::size_t l = 0; l < casts_.size(); ++l) casts_[l].intrinsics = window.level(static_cast<int>(l));
  for (std::size_t l = 0; l < derived_.size(); ++l) derived_[l].intrinsics = window.level(static_cast<int>(l) + 1);
}

void ReferencePyramid::record(engine::Stream& s, const Raycaster& raycaster, const TsdfVolume& volume,
                              const Pose& world_from_camera, ViewRange range, int cast_level) {
  if (cast_level < 0 || cast_level >= params_.levels) {
    throw std::invalid_argument(fmt::format("reference pyramid: no level {} to cast at", cast_level));
  }
  // Maps of a coarse level are sized for the whole camera's level, like level 0's.
  while (static_cast<int>(casts_.size()) <= cast_level) {
    const int l = static_cast<int>(casts_.size());
    casts_.emplace_back(context_, capacity_.level(l));
    casts_.back().intrinsics = window_.level(l);
  }
  cast_level_ = cast_level;
  const RaycastMaps& cast = casts_[static_cast<std::size_t>(cast_level)];
  raycaster.record(s, volume, cast, world_from_camera, range);  // ends with a barrier
  s.time("raycast_pyramid", [&] {
    const engine::Buffer* fine_depth = &cast.depth;
    const engine::Buffer* fine_intensity = &cast.intensity;
    Intrinsics fine = cast.intrinsics;
    const auto below = derived_.begin() + cast_level;  // the levels under the cast
    for (auto level = below; level != derived_.end(); ++level) {
      const auto push = make_push(params_, level->intrinsics, fine.width, fine.height);
      kernels_.pyramid_down(s, push, *fine_depth, *fine_intensity, level->depth, level->intensity);
      s.barrier();
      fine_depth = &level->depth;
      fine_intensity = &level->intensity;
      fine = level->intrinsics;
    }
    for (auto level = below; level != derived_.end(); ++level) {
      kernels_.vertex_map(s, make_push(params_, level->intrinsics), level->depth, level->vertex);
      kernels_.normal_map(s, make_push(params_, level->intrinsics), level->depth, level->normal);
    }
    s.barrier();
  });
}

TrackingPyramid ReferencePyramid::tracking() const {
  TrackingPyramid p;
  for (std::size_t l = 0; l < p.size(); ++l) {
    const int level = static_cast<int>(l);
    if (level < cast_level_) {
      p[l] = {nullptr, nullptr, nullptr, window_.level(level)};
    } else if (level == cast_level_) {
      const RaycastMaps& cast = casts_[l];
      p[l] = {&cast.vertex, &cast.normal, &cast.intensity, cast.intrinsics};
    } else {
      const auto& d = derived_[l - 1];
      p[l] = {&d.vertex, &d.normal, &d.intensity, d.intrinsics};
    }
  }
  return p;
}

}  // namespace slamm
