#include "robot/planning/gripper_geometry.h"

#include <algorithm>

#include "robot/kinematics/forward_kinematics.h"

namespace slamm::planning {

GripperGeometry gripper_geometry(const RobotCollisionModel& robot, robot::Side side) {
  const robot::RobotModel& model = robot.model();
  const auto& grip = model.description().gripper(side);
  GripperGeometry g;
  g.open_width = grip.open_width;
  g.closed_width = grip.closed_width;
  g.finger_length = grip.finger_length;
  const robot::ArmModel& arm = model.arm(side);
  robot::RobotState state;  // q = 0, fingers closed: the shapes near the endpoint are rigid
  const auto poses = robot::link_poses(model, state);
  const std::size_t last = *model.link_index(arm.link_names[robot::kArmDof - 1]);
  const Eigen::Isometry3d T_endpoint_base = (poses[last] * arm.endpoint).inverse();
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
  double palm_front = -1e9, tip = -1e9, finger_x = 0, body_x = 0;
  for (const LinkGeometry& lg : robot.links()) {
    if (lg.arm != side || lg.anchor != robot::kArmDof - 1) continue;
    for (const Convex& c : lg.shapes) {
      const Convex e = transformed(T_endpoint_base * poses[lg.link], c);
      const double front = support(e, z).z();
      const double half_x = std::max(support(e, x).x(), -support(e, -x).x());
      if (lg.finger) {
        tip = std::max(tip, front);
        finger_x = std::max(finger_x, half_x);
      } else {
        palm_front = std::max(palm_front, front);
        body_x = std::max(body_x, half_x);
      }
    }
  }
  g.palm_depth = -palm_front;
  g.tip_beyond = tip;
  g.finger_half_thickness = finger_x;
  g.body_half_height = body_x;
  return g;
}

}  // namespace slamm::planning
