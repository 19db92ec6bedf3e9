#include "host/mesh/mesh_views.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace slamm {
namespace {

Eigen::Vector3d point(const Mesh& mesh, std::uint32_t i) {
  const glm::vec3& p = mesh.positions[i];
  return {p.x, p.y, p.z};
}

Eigen::Vector3d colour(const Mesh& mesh, std::uint32_t i) {
  if (mesh.colours.empty()) return {200, 200, 200};
  const glm::u8vec4& c = mesh.colours[i];
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};  // BGR
}

// One view into `image` (size x size): rows of `rotation` are the image's right, down and the
// viewing direction; `centre` maps to the middle at `scale` pixels per metre.
void draw_view(const Mesh& mesh, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& centre, double scale,
               cv::Mat3b image) {
  const int size = image.rows;
  std::vector<double> depth(static_cast<std::size_t>(size) * static_cast<std::size_t>(size),
                            std::numeric_limits<double>::infinity());
  const double half = size / 2.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t ids[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    Eigen::Vector3d v[3];  // x, y in pixels, z in metres along the view
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d q = rotation * (point(mesh, ids[k]) - centre);
      v[k] = {half + scale * q.x(), half + scale * q.y(), q.z()};
    }
    const Eigen::Vector3d n = (point(mesh, ids[1]) - point(mesh, ids[0])).cross(point(mesh, ids[2]) - point(mesh, ids[0]));
    if (n.norm() == 0) continue;
    const double facing = std::abs(n.normalized().dot(rotation.row(2).transpose()));
    const Eigen::Vector3d shade =
        (colour(mesh, ids[0]) + colour(mesh, ids[1]) + colour(mesh, ids[2])) / 3 * (0.25 + 0.75 * facing);
    const cv::Vec3b bgr(cv::saturate_cast<std::uint8_t>(shade.x()), cv::saturate_cast<std::uint8_t>(shade.y()),
                        cv::saturate_cast<std::uint8_t>(shade.z()));
    // Pixel centres inside the triangle (barycentric weights of either winding).
    const double area = (v[1].x() - v[0].x()) * (v[2].y() - v[0].y()) - (v[2].x() - v[0].x()) * (v[1].y() - v[0].y());
    if (area == 0) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({v[0].x(), v[1].x(), v[2].x()}))));
    const int x1 = std::min(size - 1, static_cast<int>(std::ceil(std::max({v[0].x(), v[1].x(), v[2].x()}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({v[0].y(), v[1].y(), v[2].y()}))));
    const int y1 = std::min(size - 1, static_cast<int>(std::ceil(std::max({v[0].y(), v[1].y(), v[2].y()}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        double w[3];
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d& a = v[(k + 1) % 3];
          const Eigen::Vector3d& b = v[(k + 2) % 3];
          w[k] = ((b.x() - a.x()) * (py - a.y()) - (px - a.x()) * (b.y() - a.y())) / area;
        }
        if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
        const double z = w[0] * v[0].z() + w[1] * v[1].z() + w[2] * v[2].z();
        double& nearest = depth[static_cast<std::size_t>(y) * static_cast<std::size_t>(size) + static_cast<std::size_t>(x)];
        if (z >= nearest) continue;
        nearest = z;
        image(y, x) = bgr;
      }
    }
  }
}

}  // namespace

cv::Mat3b mesh_views(const Mesh& mesh, const MeshViewOptions& o) {
  cv::Mat3b out(o.size, o.size * std::max(1, o.views), cv::Vec3b(0, 0, 0));
  if (mesh.positions.empty()) return out;
  Eigen::Vector3d lo = point(mesh, 0), hi = lo;
  for (std::uint32_t i = 1; i < mesh.positions.size(); ++i) {
    lo = lo.cwiseMin(point(mesh, i));
    hi = hi.cwiseMax(point(mesh, i));
  }
  const Eigen::Vector3d centre = (lo + hi) / 2;
  const double radius = std::max((hi - lo).norm() / 2, 1e-9);
  const double scale = 0.9 * o.size / (2 * radius);
  const double elevation = o.elevation_deg * std::numbers::pi / 180;
  for (int k = 0; k < std::max(1, o.views); ++k) {
    const double azimuth = 2 * std::numbers::pi * k / std::max(1, o.views);
    // The viewer at (cos a cos e, sin a cos e, sin e) from the centre, looking at it, the
    // frame's z up in the image.
    const Eigen::Vector3d to_viewer(std::cos(azimuth) * std::cos(elevation), std::sin(azimuth) * std::cos(elevation),
                                    std::sin(elevation));
    const Eigen::Vector3d forward = -to_viewer;
    const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d down = forward.cross(right);
    Eigen::Matrix3d rotation;
    rotation.row(0) = right.transpose();
    rotation.row(1) = down.transpose();
    rotation.row(2) = forward.transpose();
    draw_view(mesh, rotation, centre, scale, out.colRange(k * o.size, (k + 1) * o.size));
  }
  return out;
}

}  // namespace slamm
