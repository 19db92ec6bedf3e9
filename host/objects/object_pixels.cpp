#include "host/objects/object_pixels.h"

#include <stdexcept>

#include "host/core/back_projection.h"

namespace slamm::objects {

cv::Mat1b object_pixels(const Image<std::uint16_t>& depth, const Intrinsics& k, const Pose& world_from_camera,
                        const discovery::SupportPlane& plane, const cv::Mat1b& region,
                        const Image<std::uint32_t>& exclude, const ObjectPixelParams& params) {
  if (region.cols != depth.width || region.rows != depth.height) {
    throw std::invalid_argument("object_pixels: the region is not the size of the frame");
  }
  const bool has_exclude = !exclude.pixels.empty();
  if (has_exclude && (exclude.width != depth.width || exclude.height != depth.height)) {
    throw std::invalid_argument("object_pixels: the exclusion mask is not the size of the frame");
  }
  // The plane in camera coordinates: height(p_world) = n_c . p_cam - d_c.
  const Eigen::Vector3d n_c = world_from_camera.linear().transpose() * plane.normal;
  const double d_c = plane.offset - plane.normal.dot(world_from_camera.translation());
  cv::Mat1b mask(depth.height, depth.width, std::uint8_t{0});
  for (int y = 0; y < depth.height; ++y) {
    const std::uint8_t* r = region.ptr<std::uint8_t>(y);
    std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < depth.width; ++x) {
      if (r[x] == 0 || (has_exclude && exclude.at(x, y) != 0)) continue;
      const std::uint16_t raw = depth.at(x, y);
      if (raw == 0) continue;
      const double z = raw * static_cast<double>(params.depth_scale);
      if (n_c.dot(camera_point(k, x, y, z)) - d_c > params.min_height) m[x] = 255;
    }
  }
  return mask;
}

Image<std::uint16_t> masked_depth(const Image<std::uint16_t>& depth, const cv::Mat1b& mask) {
  if (mask.cols != depth.width || mask.rows != depth.height) {
    throw std::invalid_argument("masked_depth: the mask is not the size of the frame");
  }
  Image<std::uint16_t> out(depth.width, depth.height);
  for (int y = 0; y < depth.height; ++y) {
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < depth.width; ++x) out.at(x, y) = m[x] ? depth.at(x, y) : std::uint16_t{0};
  }
  return out;
}

}  // namespace slamm::objects
