#include "robot/sim/scene.h"

#include "robot/kinematics/forward_kinematics.h"

namespace slamm::sim {

Pose camera_pose_in_world(const Scene& scene, const robot::HeadModel& head, double pan) {
  return scene.T_world_torso * robot::head_rgbd_pose(head, pan);
}

}  // namespace slamm::sim
