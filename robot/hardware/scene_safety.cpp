#include "robot/hardware/scene_safety.h"

#include "robot/sim/shape_geometry.h"

namespace slamm::hardware {

SafetyLimits scene_safety_limits(const sim::Scene& scene) {
  const sim::Pose T_base_world = scene.T_world_torso.inverse();
  const sim::PlacedBox top = sim::table_boxes(scene.table).front();
  // The table's corners in the base frame bound the box in x and y.
  Eigen::AlignedBox3d table;
  for (double sx : {-0.5, 0.5}) {
    for (double sy : {-0.5, 0.5}) {
      const Eigen::Vector3d corner(sx * top.extents.x(), sy * top.extents.y(), top.extents.z() / 2);
      table.extend(T_base_world * top.T_world_box * corner);
    }
  }
  SafetyLimits limits;
  Workspace& ws = limits.workspace;
  ws.table_top_z = table.max().z();
  ws.box.min() = Eigen::Vector3d(0.0, table.min().y() - 0.5, ws.table_top_z - 0.1);
  ws.box.max() =
      Eigen::Vector3d(table.max().x() + 0.1, table.max().y() + 0.5, ws.table_top_z + 1.0);
  return limits;
}

}  // namespace slamm::hardware
