// Parameters of E, the ICP+RGB pose estimator, and their translation into push constants.
#pragma once

#include <array>

#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "icp_push.h"

namespace slamm {

struct IcpParams {
  std::array<int, 3> iterations{10, 5, 4};             // per level, fine (0) to coarse (2); 0 skips a level
  // A level has converged when a step moves less than this (metres, and radians). Gauss-Newton
  // here shrinks each step to about a tenth of the one before (7-Scenes: 0.25 mm, 0.03 mm,
  // 0.005 mm at level 0), so the error left after a step of s is about s / 10: 0.5 mm at level
  // 0 leaves ~0.05 mm, far below the depth noise and a twentieth of the 1 mm / 0.1 degree the
  // estimate must reach. A tighter bound bought nothing measurable (7-Scenes ATE 10.29 mm with
  // 2e-5 against 10.25 with one level-0 iteration) and cost two level-0 reductions per frame,
  // the dearest work of E. Coarser levels only bring the estimate into the finer level's basin.
  std::array<double, 3> converged_step{5e-4, 5e-4, 1e-3};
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
  double min_inlier_ratio = 0.1;     // inliers / pixels, at the finest level that iterates
  int min_inliers = 100;
  double max_translation = 0.15;     // metres per frame
  double max_rotation_deg = 15.0;    // per frame
  double min_eigenvalue = 1e-3;      // of the geometric-normalised J^T J (per inlier)
};

gpu::IcpPush make_icp_push(const IcpParams& params, int level, const Intrinsics& k, const Pose& ref_from_live);

}  // namespace slamm
