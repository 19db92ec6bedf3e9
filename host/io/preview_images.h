// Images for people: false-colour depth, normals as RGB, intensity as gray (8-bit BGR/gray
// cv::Mat ready for write_image_atomic).
#pragma once

#include <glm/vec4.hpp>
#include <opencv2/core/mat.hpp>

#include "host/core/image.h"

namespace slamm::io {

// Turbo colour map over [near, far] metres; invalid (0) pixels black.
cv::Mat depth_preview(const Image<float>& depth, float near, float far);
// (n + 1) / 2 mapped to RGB, the usual normal-map colouring; invalid pixels black.
cv::Mat normal_preview(const Image<glm::vec4>& normal);
// [0, 1] -> 0..255 gray.
cv::Mat intensity_preview(const Image<float>& intensity);

}  // namespace slamm::io
