// Push constants of the ICP+RGB reduction (shaders/tracking/icp_reduce.comp).
#ifndef SLAMM_ICP_PUSH_H
#define SLAMM_ICP_PUSH_H

#include "slamm_shared.h"

SLAMM_GPU_BEGIN

struct IcpPush {
  vec4 ref_from_live[3];    // rows of the current estimate T: live camera -> reference camera
  vec4 intrinsics;          // fx, fy, cx, cy of this pyramid level (live and reference alike)
  uvec2 size;               // width, height of this level
  float max_distance;       // metres: pairs farther apart are rejected
  float min_normal_cos;     // cos of the largest normal angle a pair may have
  float geometric_scale;    // 1 / sigma_geometric (metres^-1)
  float photometric_scale;  // sqrt(photometric weight) / sigma_intensity; 0 disables the term
  float huber;              // Huber threshold on the scaled residuals
  uint pad;
};
SLAMM_CHECK_OFFSET(IcpPush, ref_from_live, 0);
SLAMM_CHECK_OFFSET(IcpPush, intrinsics, 48);
SLAMM_CHECK_OFFSET(IcpPush, size, 64);
SLAMM_CHECK_OFFSET(IcpPush, max_distance, 72);
SLAMM_CHECK_OFFSET(IcpPush, min_normal_cos, 76);
SLAMM_CHECK_OFFSET(IcpPush, geometric_scale, 80);
SLAMM_CHECK_OFFSET(IcpPush, photometric_scale, 84);
SLAMM_CHECK_OFFSET(IcpPush, huber, 88);
SLAMM_CHECK_OFFSET(IcpPush, pad, 92);
SLAMM_CHECK_SIZE(IcpPush, 96);

// Per-workgroup partial sums: 21 upper-triangular entries of J^T W J, 6 of J^T W r, the
// weighted squared error, and the number of geometric inliers.
#define SLAMM_ICP_TERMS 29

SLAMM_GPU_END

#endif  // SLAMM_ICP_PUSH_H
