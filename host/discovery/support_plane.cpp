#include "host/discovery/support_plane.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "host/discovery/frame_points.h"

namespace slamm::discovery {
namespace {

std::vector<Eigen::Vector3d> sample_points(const DiscoveryVideo& video, const SupportPlaneParams& params,
                                           std::mt19937& rng) {
  std::vector<Eigen::Vector3d> points;
  for (const DiscoveryFrame& frame : video.frames)
    for (int y = 0; y < video.K.height; y += params.pixel_step)
      for (int x = 0; x < video.K.width; x += params.pixel_step)
        if (const auto p = world_point(frame, video.K, x, y)) points.push_back(*p);
  if (points.size() > params.max_points) {
    std::shuffle(points.begin(), points.end(), rng);
    points.resize(params.max_points);
  }
  return points;
}

// Least-squares plane through points: the centroid and the direction of least spread.
SupportPlane fit_plane(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) scatter += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  SupportPlane plane;
  plane.normal = eig.eigenvectors().col(0);  // eigenvalues ascend
  plane.offset = plane.normal.dot(mean);
  return plane;
}

std::vector<Eigen::Vector3d> inliers_of(const SupportPlane& plane, const std::vector<Eigen::Vector3d>& points,
                                        double distance) {
  std::vector<Eigen::Vector3d> in;
  for (const auto& p : points)
    if (std::abs(plane.height(p)) < distance) in.push_back(p);
  return in;
}

}  // namespace

std::optional<SupportPlane> fit_support_plane(const DiscoveryVideo& video, const SupportPlaneParams& params) {
  std::mt19937 rng(params.seed);
  const std::vector<Eigen::Vector3d> points = sample_points(video, params, rng);
  if (points.size() < 3) return std::nullopt;
  std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
  SupportPlane best;
  std::size_t best_count = 0;
  for (int it = 0; it < params.iterations; ++it) {
    const Eigen::Vector3d& a = points[pick(rng)];
    const Eigen::Vector3d& b = points[pick(rng)];
    const Eigen::Vector3d& c = points[pick(rng)];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (n.norm() < 1e-9) continue;  // collinear or repeated draw
    SupportPlane h;
    h.normal = n.normalized();
    h.offset = h.normal.dot(a);
    const auto count = static_cast<std::size_t>(std::count_if(points.begin(), points.end(), [&](const Eigen::Vector3d& p) {
      return std::abs(h.height(p)) < params.inlier_distance;
    }));
    if (count > best_count) {
      best_count = count;
      best = h;
    }
  }
  if (best_count < std::max<std::size_t>(3, points.size() / 10)) return std::nullopt;
  SupportPlane plane = fit_plane(inliers_of(best, points, params.inlier_distance));
  // "Above" is the side the cameras look from: objects stand between the table and the camera.
  Eigen::Vector3d cameras = Eigen::Vector3d::Zero();
  for (const DiscoveryFrame& frame : video.frames) cameras += frame.T_wc.translation();
  cameras /= static_cast<double>(video.frames.size());
  if (plane.height(cameras) < 0) {
    plane.normal = -plane.normal;
    plane.offset = -plane.offset;
  }
  plane.inlier_fraction = static_cast<double>(inliers_of(plane, points, params.inlier_distance).size()) /
                          static_cast<double>(points.size());
  return plane;
}

}  // namespace slamm::discovery
