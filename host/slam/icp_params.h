// Parameters of E, the ICP+RGB pose estimator, and their translation into push constants.
#pragma once

#include <array>

#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "icp_push.h"

namespace slamm {

struct IcpParams {
  std::array<int, 3> iterations{10, 5, 4};             // per level, fine (0) to coarse (2)
  // A level has converged when a step moves less than this (metres, and radians): a tenth of
  // the millimetre / 0.1 degree the estimate must reach at level 0; coarser levels only have to
  // bring the estimate into the finer level's basin, and each iteration there costs a
  // reduction whose result the next level refines anyway.
  std::array<double, 3> converged_step{2e-5, 5e-5, 1e-4};
  std::array<float, 3> max_distance{0.05f, 0.07f, 0.1f};  // metres: ~10 cm at the coarse level
  float max_normal_angle_deg = 20.0f;
  float sigma_geometric = 0.01f;     // metres: scale of point-to-plane residuals
  float sigma_intensity = 0.1f;      // intensity units: scale of photometric residuals
  float photometric_weight = 0.1f;   // ElasticFusion's ~10:1 geometric to photometric
  float huber = 1.0f;                // on scaled residuals
  // Levenberg term: J^T J + damping * inliers * I. 0 for the scene (its geometry constrains
  // every direction, and the conditioning rule below reports when it does not); objects use a
  // little, so that a direction no term sees (a plain cylinder about its axis) stays put.
  double damping = 0;
  // Failure rules: reported instead of a pose.
  double min_inlier_ratio = 0.1;     // level-0 inliers / level-0 pixels
  int min_inliers = 100;
  double max_translation = 0.15;     // metres per frame
  double max_rotation_deg = 15.0;    // per frame
  double min_eigenvalue = 1e-3;      // of the geometric-normalised J^T J (per inlier)
};

gpu::IcpPush make_icp_push(const IcpParams& params, int level, const Intrinsics& k, const Pose& ref_from_live);

}  // namespace slamm
