#include "robot/sim/scene.h"

namespace slamm::sim {

Pose camera_pose_in_world(const Scene& scene) {
  const Camera& c = scene.camera;
  // OpenCV axes: z along the view ray, x to the image's right, y down (away from torso +z).
  const Eigen::Vector3d z = (c.look_at_in_torso - c.position_in_torso).normalized();
  const Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d y = z.cross(x);
  Pose T_torso_camera = Pose::Identity();
  T_torso_camera.linear().col(0) = x;
  T_torso_camera.linear().col(1) = y;
  T_torso_camera.linear().col(2) = z;
  T_torso_camera.translation() = c.position_in_torso;
  return scene.T_world_torso * T_torso_camera;
}

}  // namespace slamm::sim
