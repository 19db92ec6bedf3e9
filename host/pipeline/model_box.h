// A learned object's box from its model: the mesh's bounds along the model volume's axes (the
// discovered box's), posed where the model was last tracked. Once an object was seen from more
// sides than discovery saw, and has moved, this is where it is and how big: report.json's
// extents and the grasp's target come from here.
//
// The bounds centre on what was seen: an object's far side is short of it, so their middle lies
// towards the camera (the default scene's figure: 7.7 mm). A grasp of a round object that far
// off its axis closes on its flank, and the figure slid out of the fingers as the arm lifted
// it (4 mm off it was held). So the cross-sections of the mesh's middle height are fitted with
// circles, and where most slices are round (their points close to the circle, their normals
// pointing away from its centre), the box is centred on its axis, 2 r wide both ways, and the
// planner told the object is round.
#pragma once

#include <string>

#include <Eigen/Core>

#include "host/core/pose.h"
#include "host/mesh/mesh.h"
#include "host/objects/object_model.h"
#include "robot/planning/planning_scene.h"

namespace slamm {

struct ModelBox {
  Pose world_from_box = Pose::Identity();  // the box's centre, the model volume's axes
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();
  bool round = false;  // an upright cylinder: the box is its axis-centred bound
};

struct RoundnessRule {
  double band_low = 0.25, band_high = 0.75;  // the heights (shares of the box's) whose vertices are fitted
  // The band's slices, each fitted on its own; most must be round (a part that stands out -
  // the figure's goggles - spoils one).
  int slices = 3;
  std::size_t min_points = 30;                // per slice
  // Of the points' distances to the circle: the mesh's own noise is a millimetre or so (the
  // default scene's figure 1.1 mm, 5 % of its radius; its button 0.4 mm). Two sides of a box
  // can fit a circle to 5.5 % of its radius: the normals below are what tell them apart.
  double max_rms_m = 0.002;
  double max_rms_share = 0.07;
  // The median angle between the section's surface normals and the directions from the axis:
  // a cylinder's follow them (the default scene's figure 7 degrees, its button 2); a box's
  // faces keep theirs, 22 degrees or more off, however the L of two sides fits a circle.
  double max_normal_deg = 12;
  double min_arc_deg = 120;          // what one view of a cylinder shows, and more
  double max_width_over_seen = 1.3;  // 2 r over the bounds' wider horizontal extent
};

// `mesh`: model.mesh() (in the model's frame), not empty; throws std::invalid_argument if it is.
ModelBox model_box(const objects::ObjectModel& model, const Mesh& mesh, const RoundnessRule& rule = {});

// The planner's estimate of the object the model learned, named `name`.
planning::ObjectEstimate model_estimate(const ModelBox& box, const std::string& name);

}  // namespace slamm
