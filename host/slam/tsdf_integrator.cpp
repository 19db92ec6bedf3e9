#include "host/slam/tsdf_integrator.h"

#include "engine/texel_view.h"
#include "host/core/pixel_window.h"
#include "slamm_shaders/registry.h"

namespace slamm {
namespace {

using engine::BindingType;

constexpr auto kBuffer = BindingType::StorageBuffer;
constexpr auto kTexels = BindingType::StorageTexelBuffer;

std::uint64_t tile_count(const Intrinsics& k) {
  const auto tx = static_cast<std::uint64_t>((k.width + SLAMM_DEPTH_TILE - 1) / SLAMM_DEPTH_TILE);
  const auto ty = static_cast<std::uint64_t>((k.height + SLAMM_DEPTH_TILE - 1) / SLAMM_DEPTH_TILE);
  return tx * ty;
}

}  // namespace

TsdfIntegrator::TsdfIntegrator(engine::Context& context, const Intrinsics& intrinsics)
    : capacity_(intrinsics),
      intrinsics_(intrinsics),
      tiles_(context, {&shaders::fusion_depth_tiles, {kTexels, kTexels, kBuffer, kTexels, kBuffer}, sizeof(gpu::TsdfViewPush), {8, 8, 1}, {}}),
      cull_(context, {&shaders::fusion_cull_bricks, {kBuffer, kBuffer, kBuffer, kBuffer}, sizeof(gpu::TsdfViewPush), {64, 1, 1}, {}}),
      brick_dispatch_(context, {&shaders::fusion_brick_dispatch, {kBuffer}, 0, {1, 1, 1}, {}}),
      // A workgroup per brick, an invocation per column of its voxels (integrate.comp).
      integrate_(context, {&shaders::fusion_integrate, {kTexels, kTexels, kTexels, kBuffer, kTexels, kBuffer, kTexels, kTexels},
                           sizeof(gpu::TsdfViewPush), {SLAMM_BRICK, SLAMM_BRICK, 1}, {}}),
      tile_buffer_(context, tile_count(intrinsics) * 48, engine::MemoryIntent::DeviceLocal, "depth tiles"),  // 3 vec4
      frame_bounds_(context, 8, engine::MemoryIntent::DeviceLocal, "depth tiles' frame bounds") {}

void TsdfIntegrator::set_window(const Intrinsics& window) {
  check_window(window, capacity_, "fusion");
  intrinsics_ = window;
}

void TsdfIntegrator::record(engine::Stream& s, const TsdfVolume& volume, const engine::Buffer& depth,
                            const engine::Buffer& normal, const engine::Buffer& rgba, const engine::Buffer* mask,
                            const Pose& world_from_camera, ViewRange range, MaskUse use) const {
  auto push = make_view_push(volume, intrinsics_, world_from_camera, range);
  push.flags = mask ? (use == MaskUse::heal ? 3u : 1u) : 0u;
  if (volume.config().fuse_all_free_space) push.flags |= 4u;
  const auto& list = volume.brick_list();
  // Without a mask any buffer may stand in for it: neither shader reads it (flags bit 0).
  const engine::Buffer& pixel_mask = mask ? *mask : depth;
  const engine::TexelView& depth_texels = depth.texels(VK_FORMAT_R32_SFLOAT);
  const engine::TexelView& normal_texels = normal.texels(VK_FORMAT_R32G32B32A32_SFLOAT);
  const engine::TexelView& mask_texels = pixel_mask.texels(VK_FORMAT_R32_UINT);
  s.time("integrate_cull", [&] {
    const auto tiles_x = static_cast<std::uint32_t>((intrinsics_.width + SLAMM_DEPTH_TILE - 1) / SLAMM_DEPTH_TILE);
    const auto tiles_y = static_cast<std::uint32_t>((intrinsics_.height + SLAMM_DEPTH_TILE - 1) / SLAMM_DEPTH_TILE);
    s.fill(frame_bounds_, SLAMM_POSITIVE_INFINITY_BITS, 0, 4);
    s.fill(frame_bounds_, 0u, 4, 4);
    s.barrier();
    s.dispatch_2d(tiles_, {depth_texels, normal_texels, tile_buffer_, mask_texels, frame_bounds_}, push, tiles_x, tiles_y);
    s.fill(list, 0u, 0, 16);
    s.barrier();
    s.dispatch(cull_, {tile_buffer_, list, volume.brick_flags(), frame_bounds_}, push,
               engine::groups_for_count(volume.bricks(), 64));
    s.barrier();
    s.dispatch(brick_dispatch_, {list}, nullptr, 0, engine::Groups{1, 1, 1});
    s.barrier();
  });
  s.time("integrate", [&] {
    s.dispatch_indirect(integrate_,
                        {depth_texels, rgba.texels(VK_FORMAT_R32_UINT), mask_texels, list, normal_texels,
                         volume.brick_flags(), volume.tsdf_words(), volume.colour_words()},
                        push, list, 4);
    s.barrier();
  });
}

}  // namespace slamm
