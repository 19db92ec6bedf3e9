// Upsilon: ray casts a TsdfVolume into a virtual camera on the GPU (shaders/raycast/raycast.comp).
// The outputs are camera-frame maps of the virtual camera, like the Preprocessor's, so that
// tracking compares like with like.
#pragma once

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/kernel.h"
#include "engine/stream.h"
#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/slam/tsdf_view.h"
#include "host/slam/tsdf_volume.h"

#include <glm/vec4.hpp>

namespace slamm {

// Device maps of one virtual view.
struct RaycastMaps {
  RaycastMaps(engine::Context& context, const Intrinsics& k);
  Intrinsics intrinsics;
  engine::Buffer depth;      // float, metres (0 = miss)
  engine::Buffer vertex;     // vec4
  engine::Buffer normal;     // vec4
  engine::Buffer rgba;       // uint RGBA8
  engine::Buffer intensity;  // float
  engine::Buffer gray;       // float, Phong-shaded virtual gray
  // Scratch of the cast: each ray tile's depth range of surface bricks (ray_ranges.comp),
  // sized for these intrinsics (a window of them needs fewer tiles).
  engine::Buffer ray_ranges;
};

// The same maps on the host (what read_back gives and the CPU reference returns).
struct RaycastImages {
  Image<float> depth;
  Image<glm::vec4> vertex;
  Image<glm::vec4> normal;
  Image<std::uint32_t> rgba;
  Image<float> intensity;
  Image<float> gray;
};
RaycastImages read_back(engine::Context& context, const RaycastMaps& maps);

class Raycaster {
 public:
  // skip_empty_bricks = false marches every brick (the benchmark's baseline).
  explicit Raycaster(engine::Context& context, bool skip_empty_bricks = true);
  // Records one ray cast (timing scope "raycast").
  void record(engine::Stream& stream, const TsdfVolume& volume, const RaycastMaps& maps,
              const Pose& world_from_camera, ViewRange range = {}) const;

 private:
  bool skip_empty_bricks_;
  engine::Kernel ranges_;
  engine::Kernel kernel_;
};

}  // namespace slamm
