#include "host/slam/tsdf_view.h"

namespace slamm {

gpu::TsdfViewPush make_view_push(const TsdfVolume& volume, const Intrinsics& k, const Pose& world_from_camera,
                                 ViewRange range) {
  const Pose camera_from_volume = world_from_camera.inverse() * volume.config().world_from_volume;
  const Eigen::Matrix4d m = camera_from_volume.matrix();
  gpu::TsdfViewPush p{};
  for (int r = 0; r < 3; ++r) {
    p.camera_from_volume[r] = {static_cast<float>(m(r, 0)), static_cast<float>(m(r, 1)),
                               static_cast<float>(m(r, 2)), static_cast<float>(m(r, 3))};
  }
  p.intrinsics = {k.fx, k.fy, k.cx, k.cy};
  p.image_size = {static_cast<gpu::uint>(k.width), static_cast<gpu::uint>(k.height)};
  const VkDeviceAddress address = volume.voxels().device_address();
  p.voxels = {static_cast<gpu::uint>(address & 0xffffffffu), static_cast<gpu::uint>(address >> 32)};
  p.n = static_cast<gpu::uint>(volume.resolution());
  p.voxel_size = static_cast<float>(volume.voxel_size());
  p.truncation = static_cast<float>(volume.truncation());
  p.max_weight = volume.config().max_weight;
  p.near_plane = range.near_plane;
  p.far_plane = range.far_plane;
  return p;
}

}  // namespace slamm
