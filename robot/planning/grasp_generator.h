// Grasp candidates for a parallel gripper on an object's bounding box (paper section III-B):
// top-down grasps (approach straight down, fingers closing across one horizontal axis) and
// side grasps (horizontal approach, fingers closing horizontally), for every direction across
// which the object fits in the gripper's stroke with a clearance. Each has a pre-grasp the
// given distance back along the approach. Whether a candidate is feasible is not decided
// here: IK and collision checking do that.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "robot/planning/gripper_geometry.h"
#include "robot/planning/target_box.h"

namespace slamm::planning {

struct GraspOptions {
  double finger_clearance = 0.003;     // free gap each side of the object when open (m)
  double palm_clearance = 0.005;       // palm to the object's near face (m)
  double table_clearance = 0.015;      // fingertips above the table (m)
  double side_table_clearance = 0.01;  // the gripper body above the table in side grasps (m)
  double min_overlap = 0.015;          // fingers reach at least this far over the object (m)
  double pre_grasp_distance = 0.10;    // m back along the approach
  int round_directions = 12;           // closing directions tried on round objects (of 360 deg)
};

struct GraspCandidate {
  enum class Kind { top_down, side };
  Kind kind = Kind::top_down;
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();      // endpoint pose (base frame)
  Eigen::Isometry3d pre_grasp = Eigen::Isometry3d::Identity();  // endpoint pose (base frame)
  double width = 0;  // the object's extent across the fingers (m)
  std::string label;
};
const char* to_string(GraspCandidate::Kind kind);

// Candidates for the object resting on a table whose top is at table_z (base frame), ordered
// by preference: top-down first; within a kind, the ones that suit an arm reaching from
// `shoulder` (base frame) first.
std::vector<GraspCandidate> generate_grasps(const TargetBox& target, const GripperGeometry& gripper,
                                            double table_z, const Eigen::Vector3d& shoulder,
                                            const GraspOptions& options = {});

// Endpoint orientation from the approach direction (endpoint z) and the closing axis (y).
Eigen::Matrix3d gripper_orientation(const Eigen::Vector3d& approach,
                                    const Eigen::Vector3d& closing);

}  // namespace slamm::planning
