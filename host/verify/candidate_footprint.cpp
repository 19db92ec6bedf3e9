#include "host/verify/candidate_footprint.h"

#include <vector>

#include <opencv2/imgproc.hpp>

namespace slamm {

std::optional<cv::Mat1b> box_footprint(const OrientedBox& box, const Pose& world_from_camera, const Intrinsics& k) {
  const Pose camera_from_world = world_from_camera.inverse(Eigen::Isometry);
  std::vector<cv::Point> corners;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d sign((c & 1) ? 0.5 : -0.5, (c & 2) ? 0.5 : -0.5, (c & 4) ? 0.5 : -0.5);
    const Eigen::Vector3d p = camera_from_world * (box.centre + box.axes * sign.cwiseProduct(box.extents));
    if (p.z() <= 1e-3) return std::nullopt;
    corners.emplace_back(cvRound(double{k.fx} * p.x() / p.z() + double{k.cx}),
                         cvRound(double{k.fy} * p.y() / p.z() + double{k.cy}));
  }
  std::vector<cv::Point> hull;
  cv::convexHull(corners, hull);
  cv::Mat1b mask(k.height, k.width, std::uint8_t{0});
  cv::fillConvexPoly(mask, hull, cv::Scalar(255));
  if (cv::countNonZero(mask) == 0) return std::nullopt;
  return mask;
}

}  // namespace slamm
