#include "robot/sim/table_workspace.h"

#include "robot/sim/shape_geometry.h"

namespace slamm::sim {

robot::Workspace table_workspace(const Table& table, const Pose& T_world_base) {
  const Pose T_base_world = T_world_base.inverse();
  const PlacedBox top = table_boxes(table).front();
  // The table's corners in the base frame bound the box in x and y.
  Eigen::AlignedBox3d corners;
  for (double sx : {-0.5, 0.5}) {
    for (double sy : {-0.5, 0.5}) {
      const Eigen::Vector3d corner(sx * top.extents.x(), sy * top.extents.y(), top.extents.z() / 2);
      corners.extend(T_base_world * top.T_world_box * corner);
    }
  }
  robot::Workspace ws;
  ws.table_top_z = corners.max().z();
  ws.box.min() = Eigen::Vector3d(0.0, corners.min().y() - 0.5, ws.table_top_z - 0.1);
  ws.box.max() =
      Eigen::Vector3d(corners.max().x() + 0.1, corners.max().y() + 0.5, ws.table_top_z + 1.0);
  return ws;
}

}  // namespace slamm::sim
