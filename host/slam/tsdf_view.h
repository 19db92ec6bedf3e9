// The push constants that place one TSDF volume in front of one camera (fusion and ray casting).
#pragma once

#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/slam/tsdf_volume.h"
#include "tsdf_push.h"

namespace slamm {

struct ViewRange {
  float near_plane = 0.1f;  // metres
  float far_plane = 8.0f;
};

gpu::TsdfViewPush make_view_push(const TsdfVolume& volume, const Intrinsics& k, const Pose& world_from_camera,
                                 ViewRange range = {});

}  // namespace slamm
