// The dominant support plane of a discovery video (the table top): RANSAC over the depth points
// of all frames in the world frame, refined by least squares on its inliers. Candidates are the
// segments that stand on it (host/discovery/candidates.h); the floor below it and the wall
// behind it are not.
#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include "host/discovery/video_segmentation.h"

namespace slamm::discovery {

struct SupportPlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, pointing to the side the cameras are on
  double offset = 0;                                  // the plane is normal . p = offset
  double inlier_fraction = 0;                         // of the sampled points

  // Signed distance of p from the plane, positive on the cameras' side ("above").
  double height(const Eigen::Vector3d& p) const { return normal.dot(p) - offset; }
};

struct SupportPlaneParams {
  int pixel_step = 4;             // sample every 4th pixel of every 4th row of each frame
  std::size_t max_points = 20000; // then at most this many points, drawn at random
  int iterations = 300;           // RANSAC hypotheses: the table fills a third or more of a view,
                                  // so 300 draws miss it with probability < 1e-10
  double inlier_distance = 0.015; // metres: Kinect-like noise at 1-1.5 m is a few millimetres
  std::uint32_t seed = 1;         // the same video always gives the same plane
};

// Needs the frames' poses to put every frame in one world frame (identity poses are right only
// for a still camera). Nothing when fewer than 3 depth points, or no plane holds 10 % of them.
std::optional<SupportPlane> fit_support_plane(const DiscoveryVideo& video, const SupportPlaneParams& params = {});

}  // namespace slamm::discovery
