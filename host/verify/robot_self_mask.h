// The robot's own links in the camera image, from its known joint state (DESIGN.md section 5:
// "or the arm becomes an object"): the links' collision shapes posed by forward kinematics and
// rendered alone (host/sim's renderer with draw_scene = false), then dilated, since the depth
// sensor smears a link's silhouette by a pixel or two and the collision shapes are not exact.
// The result is Gamma's exclusion mask (motion_detector.h). Each robot pixel holds the depth
// of the nearest link surface within the dilation, so that what stands in front of the robot
// (a held object between the fingers) can be told from the robot (host/objects/robot_exclusion.h).
#pragma once

#include <cstdint>

#include "engine/context.h"
#include "host/core/image.h"
#include "host/sim/scene_renderer.h"

namespace slamm {

// 0 where no robot link's mask id (1000 + l) is within dilate_px pixels; elsewhere the depth
// in millimetres (rounded up, at least 1) of the nearest link surface among those pixels,
// from `depth` (camera z in metres, noise-free: SimFrame::depth_ideal).
Image<std::uint32_t> robot_pixels(const Image<std::uint32_t>& mask_ids, const Image<float>& depth, int dilate_px);

class RobotSelfMask {
 public:
  // The scene supplies the camera (size, intrinsics) and the robot's placement.
  RobotSelfMask(engine::Context& context, const sim::Scene& scene, const robot::RobotModel& robot,
                int dilate_px = 4);

  // The exclusion mask at a joint state, seen from T_world_camera (robot_pixels: non-zero on
  // the robot, the value its nearest surface's depth in mm).
  Image<std::uint32_t> render(const robot::RobotState& joints, const sim::Pose& T_world_camera);

 private:
  SimState state_;
  SceneRenderer renderer_;
  int dilate_px_;
};

}  // namespace slamm
