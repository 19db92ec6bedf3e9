// Contour alignment of an object standing on the table: the planar motion (two translations in
// the support plane and a turn about its normal) that puts the model's predicted outline onto
// the outline of the object's pixels in the live frame. E (ICP + RGB) is blind to a plain slab
// sliding along its own top: the top constrains only height and tilt, a plain colour nothing,
// and the few pixels of its sides lose to both while a finger hides one of them. Its outline
// sees the slide directly. Chamfer matching in the manner of edge-based trackers: each outline
// point's residual is the signed distance (pixels) of its projection to the observed mask's
// boundary, minimised by Gauss-Newton with Huber weights over the three planar parameters.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/discovery/support_plane.h"

namespace slamm::objects {

struct ContourAlignmentParams {
  int iterations = 8;
  double huber_px = 1.5;       // residuals beyond this weigh huber / |r|
  double max_residual_px = 12; // outline points farther than this from the boundary are left out
  int exclude_margin_px = 6;   // and those this close to an excluded (robot) pixel
  int min_points = 40;         // fewer usable outline points: no alignment
  double max_translation = 0.015;  // metres: a larger correction is not a refinement of E
  double max_rotation_deg = 6;
  // An outline within this (mean robust residual) already agrees, and E's pose is kept: a
  // model of 2 mm voxels seen from a metre has an outline about a pixel rough (0.7-0.9 px on a
  // correctly tracked box; corrections taken at 0.75 px fitted that roughness and walked a
  // pushed box 4 mm off in 12 frames). Otherwise the correction must lower the mean robust
  // cost by at least min_improvement of it.
  double agree_px = 1.0;
  double min_improvement = 0.1;
};

struct ContourAlignment {
  bool applied = false;
  std::string failure;  // why not applied
  // World-frame motion to apply on the left of the object's pose: T_wi' = correction * T_wi.
  Pose correction = Pose::Identity();
  int points = 0;                   // outline points used
  double residual_before_px = 0;    // mean robust residual (Huber cost per point, as pixels)
  double residual_after_px = 0;
};

// `outline_world`: 3D points of the model's predicted outline at the object's current pose (the
// surface points under the predicted silhouette's boundary pixels). `observed`: 255 on the
// object's pixels in the live frame; `exclude`: non-zero where the robot (or anything that may
// hide the object) is, or empty. The motion keeps the object on `table`: it slides along the
// plane and turns about its normal through the centroid of the outline points used. The
// model is fused from object pixels too, so its outline ends where theirs does at the table.
ContourAlignment align_contour(const std::vector<Eigen::Vector3d>& outline_world, const cv::Mat1b& observed,
                               const cv::Mat1b& exclude, const Intrinsics& k, const Pose& world_from_camera,
                               const discovery::SupportPlane& table, const ContourAlignmentParams& params = {});

}  // namespace slamm::objects
