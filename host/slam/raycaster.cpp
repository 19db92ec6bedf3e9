#include "host/slam/raycaster.h"

#include "engine/texel_view.h"
#include "host/core/gpu_image.h"
#include "slamm_shaders/registry.h"

namespace slamm {
namespace {

std::uint64_t pixels(const Intrinsics& k) {
  return static_cast<std::uint64_t>(k.width) * static_cast<std::uint64_t>(k.height);
}

engine::Buffer map(engine::Context& c, const Intrinsics& k, std::uint64_t bytes_per_pixel, const char* name) {
  return engine::Buffer(c, pixels(k) * bytes_per_pixel, engine::MemoryIntent::DeviceLocal, name);
}

std::uint64_t ray_tiles(const Intrinsics& k) {
  const auto tx = static_cast<std::uint64_t>((k.width + SLAMM_RAY_TILE - 1) / SLAMM_RAY_TILE);
  const auto ty = static_cast<std::uint64_t>((k.height + SLAMM_RAY_TILE - 1) / SLAMM_RAY_TILE);
  return tx * ty;
}

constexpr auto kBuffer = engine::BindingType::StorageBuffer;
constexpr auto kTexels = engine::BindingType::StorageTexelBuffer;

}  // namespace

RaycastMaps::RaycastMaps(engine::Context& context, const Intrinsics& k)
    : intrinsics(k),
      depth(map(context, k, 4, "raycast depth")),
      vertex(map(context, k, 16, "raycast vertex")),
      normal(map(context, k, 16, "raycast normal")),
      rgba(map(context, k, 4, "raycast colour")),
      intensity(map(context, k, 4, "raycast intensity")),
      gray(map(context, k, 4, "raycast gray")),
      ray_ranges(context, ray_tiles(k) * 2 * 4, engine::MemoryIntent::DeviceLocal, "raycast ray ranges") {}

RaycastImages read_back(engine::Context& context, const RaycastMaps& maps) {
  const int w = maps.intrinsics.width, h = maps.intrinsics.height;
  return {download_image<float>(context, maps.depth, w, h), download_image<glm::vec4>(context, maps.vertex, w, h),
          download_image<glm::vec4>(context, maps.normal, w, h),
          download_image<std::uint32_t>(context, maps.rgba, w, h),
          download_image<float>(context, maps.intensity, w, h), download_image<float>(context, maps.gray, w, h)};
}

Raycaster::Raycaster(engine::Context& context, bool skip_empty_bricks)
    : skip_empty_bricks_(skip_empty_bricks),
      ranges_(context, {&shaders::raycast_ray_ranges,
                        std::vector<engine::BindingType>(2, engine::BindingType::StorageBuffer),
                        sizeof(gpu::TsdfViewPush),
                        {64, 1, 1},
                        {}}),
      kernel_(context, {&shaders::raycast_raycast,
                        {kBuffer, kBuffer, kBuffer, kBuffer, kBuffer, kBuffer, kTexels, kBuffer, kTexels, kTexels},
                        sizeof(gpu::TsdfViewPush),
                        {8, 8, 1},
                        {engine::SpecConstant::u32(3, skip_empty_bricks ? 1u : 0u)}}) {}

void Raycaster::record(engine::Stream& s, const TsdfVolume& volume, const RaycastMaps& maps,
                       const Pose& world_from_camera, ViewRange range) const {
  const auto push = make_view_push(volume, maps.intrinsics, world_from_camera, range);
  s.time("raycast", [&] {
    if (skip_empty_bricks_) {
      const std::uint64_t tiles = ray_tiles(maps.intrinsics);
      s.fill(maps.ray_ranges, SLAMM_POSITIVE_INFINITY_BITS, 0, tiles * 4);
      s.fill(maps.ray_ranges, 0u, tiles * 4, tiles * 4);
      s.barrier();
      s.dispatch(ranges_, {volume.brick_flags(), maps.ray_ranges}, push, engine::groups_for_count(volume.bricks(), 64));
      s.barrier();
    }
    s.dispatch_2d(kernel_,
                  {maps.depth, maps.vertex, maps.normal, maps.rgba, maps.intensity, maps.gray,
                   volume.brick_flags().texels(VK_FORMAT_R32_UINT), maps.ray_ranges, volume.tsdf_words(),
                   volume.colour_words()},
                  push,
                  static_cast<std::uint32_t>(maps.intrinsics.width),
                  static_cast<std::uint32_t>(maps.intrinsics.height));
    s.barrier();
  });
}

}  // namespace slamm
