// Which pixels of a live frame show one table-top object (the mask its 3D model is tracked and
// fused with): inside the object's image region (its model's predicted silhouette, inflated to
// cover what it moved since, or its discovery segment), with a depth reading, standing above
// the support plane - the table around and under the object is the largest thing in the
// region and must not be fused into the object - and not the robot's own links.
#pragma once

#include <cstdint>
#include <opencv2/core/mat.hpp>

#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/discovery/support_plane.h"

namespace slamm::objects {

struct ObjectPixelParams {
  double min_height = 0.006;   // metres above the plane: ~3 sigma of the sensor's depth noise at 1 m
  float depth_scale = 0.001f;  // metres per raw unit
};

// 255 where a pixel belongs to the object. `region` (255 = may be the object) and `exclude`
// (non-zero = robot; may be empty) have the frame's size.
cv::Mat1b object_pixels(const Image<std::uint16_t>& depth, const Intrinsics& k, const Pose& world_from_camera,
                        const discovery::SupportPlane& plane, const cv::Mat1b& region,
                        const Image<std::uint32_t>& exclude, const ObjectPixelParams& params = {});

// The depth image with every pixel outside `mask` set to 0 (no reading): the object's frame as
// the preprocessor, tracker and fusion see it.
Image<std::uint16_t> masked_depth(const Image<std::uint16_t>& depth, const cv::Mat1b& mask);

}  // namespace slamm::objects
