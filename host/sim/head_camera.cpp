#include "host/sim/head_camera.h"

namespace slamm {

sim::Pose head_camera_pose(const sim::Scene& scene, const robot::HeadModel& head, double pan) {
  // head.origin is the pan joint's frame (in the torso frame) at pan 0; turning about its axis
  // by `pan` moves everything mounted on the head, the camera included.
  const sim::Pose pan_in_torso =
      head.origin * Eigen::AngleAxisd(pan, head.axis.normalized()) * head.origin.inverse();
  return scene.T_world_torso * pan_in_torso * scene.T_world_torso.inverse() *
         sim::camera_pose_in_world(scene);
}

Intrinsics camera_intrinsics(const sim::Camera& c) {
  return {static_cast<float>(c.fx),
          static_cast<float>(c.fy),
          static_cast<float>(c.cx),
          static_cast<float>(c.cy),
          c.width,
          c.height};
}

}  // namespace slamm
