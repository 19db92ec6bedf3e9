// Poke candidates (paper section III-B): the closed fingers, pointing down, start a few cm
// before the object on the side opposite the push direction at about half its height and push
// horizontally to a few cm past its centre. The push direction is chosen so that the object
// moves away from the other objects and stays on the table: every horizontal direction is
// scored by the clearance its predicted sweep keeps from the other objects' footprints, those
// that would push the object off the table (or too near its edge) are dropped. Far from the
// robot a vertical gripper is out of reach near the table (Baxter's vertical tool reaches
// about 0.8 m forward at table height), so each direction also comes with the gripper leaned
// back towards the robot (fingertips ahead of the hand).
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "robot/planning/gripper_geometry.h"
#include "robot/planning/planning_scene.h"
#include "robot/planning/target_box.h"

namespace slamm::planning {

struct PokeOptions {
  int directions = 16;              // push headings tried (of 360 deg)
  double standoff = 0.04;           // start this far before the object's near face (m)
  double past_centre = 0.03;        // end this far past the object's centre (m)
  double height_fraction = 0.5;     // contact height as a fraction of the object's height
  double table_clearance = 0.015;   // fingertips above the table (m)
  double table_edge_margin = 0.03;  // the pushed object's footprint stays this far inside (m)
  // Clearance beyond this is "far enough": more does not rank a direction higher, so that
  // reachability (directions pushing away from the robot) decides among the safe ones.
  double enough_clearance = 0.08;
  // Lean of the fingers from vertical, tried in this order for each direction (deg).
  std::vector<double> tilts_deg = {0, 30, 50};
};

struct PokeCandidate {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();     // unit, horizontal (base frame)
  Eigen::Isometry3d start = Eigen::Isometry3d::Identity();  // endpoint poses (base frame)
  Eigen::Isometry3d end = Eigen::Isometry3d::Identity();
  double push_distance = 0;  // predicted travel of the object (m)
  double clearance = 0;      // predicted gap to the nearest other object along the sweep (m)
  double tilt_deg = 0;       // lean of the fingers from vertical
};

// Candidates, best first: by direction, then by lean; each appears twice (the fingers'
// closing axis either way across the push: the wrist reaches them differently).
std::vector<PokeCandidate> generate_pokes(const TargetBox& target, const PlanningScene& scene,
                                          const GripperGeometry& gripper,
                                          const PokeOptions& options = {});

}  // namespace slamm::planning
