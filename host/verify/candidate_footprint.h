// Where a candidate object C'_i lies in a camera's image: its oriented 3D box (centroid, axes
// and extents in the world frame, as discovery estimated them) projected into the view and
// filled. Motion verification counts the motion pixels inside it: a candidate that moves leaves
// its box (the model still shows it there, the live frame does not) and enters another.
#pragma once

#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "host/core/intrinsics.h"
#include "host/core/pose.h"

namespace slamm {

struct OrientedBox {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();       // world frame
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();     // columns: unit axes in the world frame
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();      // full lengths along the axes, metres
};

// The box's filled image region (255 inside), clipped to the image; nullopt when a corner lies
// behind the camera or the box projects outside the image entirely.
std::optional<cv::Mat1b> box_footprint(const OrientedBox& box, const Pose& world_from_camera, const Intrinsics& k);

}  // namespace slamm
