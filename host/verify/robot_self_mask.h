// The robot's own links in the camera image, from its known joint state (DESIGN.md section 5:
// "or the arm becomes an object"): the links' collision shapes posed by forward kinematics and
// rendered alone (host/sim's renderer with draw_scene = false), then dilated, since the depth
// sensor smears a link's silhouette by a pixel or two and the collision shapes are not exact.
// The result is Gamma's exclusion mask (motion_detector.h).
#pragma once

#include <cstdint>

#include "engine/context.h"
#include "host/core/image.h"
#include "host/sim/scene_renderer.h"

namespace slamm {

// 1 where a robot link's mask id (1000 + l) is within dilate_px pixels, 0 elsewhere.
Image<std::uint32_t> robot_pixels(const Image<std::uint32_t>& mask_ids, int dilate_px);

class RobotSelfMask {
 public:
  // The scene supplies the camera (size, intrinsics) and the robot's placement.
  RobotSelfMask(engine::Context& context, const sim::Scene& scene, const robot::RobotModel& robot,
                int dilate_px = 4);

  // The exclusion mask at a joint state, seen from T_world_camera.
  Image<std::uint32_t> render(const robot::RobotState& joints, const sim::Pose& T_world_camera);

 private:
  SimState state_;
  SceneRenderer renderer_;
  int dilate_px_;
};

}  // namespace slamm
