#include "host/sim/head_camera.h"

namespace slamm {

sim::Pose head_camera_pose(const sim::Scene& scene, const robot::HeadModel& head, double pan) {
  return sim::camera_pose_in_world(scene, head, pan);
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
