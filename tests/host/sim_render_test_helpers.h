// Helpers of tests/host/test_sim_render_gpu.cpp: small scenes and camera poses, signed
// distances of the scene's and the robot's shapes (written from robot/'s own types, not from
// host/sim's RenderWorld, so that tests check the renderer's posing independently), and
// previews of colour and mask images for figures.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <opencv2/core.hpp>
#include <random>
#include <variant>

#include "host/core/image.h"
#include "host/sim/scene_renderer.h"
#include "robot/kinematics/description.h"
#include "robot/sim/scene.h"
#include "robot/sim/scene_parser.h"
#include "tests/support/look_at.h"

namespace slamm::test_sim {

using Eigen::Vector3d;
using sim::Pose;
using test::look_at;

// The default scene's camera at a quarter of its resolution (160 x 120), so tests run in seconds
// on lavapipe. Pixel centres keep their place: c' = (c + 0.5) / 4 - 0.5.
inline sim::Scene small_scene(sim::Scene scene = sim::default_scene(), int divisor = 4) {
  auto& c = scene.camera;
  c.width /= divisor;
  c.height /= divisor;
  c.fx /= divisor;
  c.fy /= divisor;
  c.cx = (c.cx + 0.5) / divisor - 0.5;
  c.cy = (c.cy + 0.5) / divisor - 0.5;
  return scene;
}

inline sim::DepthNoise no_noise() { return {}; }

// T_world_camera at `eye` looking at `target`, image "up" towards world +z (as the scene mount).
inline Pose random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  Pose T = Pose::Identity();
  T.linear() = Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  return T;
}

inline std::uint32_t mask_at(const SimFrame& f, int x, int y) { return f.mask.at(x, y); }

inline Vector3d pixel_point(const SimFrame& f, int x, int y, double depth) {
  const auto& k = f.intrinsics;
  const Vector3d ray((x - double{k.cx}) / double{k.fx}, (y - double{k.cy}) / double{k.fy}, 1.0);
  return f.T_world_camera * (ray * depth);
}

// ---- Signed distances (negative inside) -------------------------------------------------

inline double sdf_box(const Vector3d& p, const Vector3d& half) {
  const Vector3d q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}
inline double sdf_segment(const Vector3d& p, const Vector3d& a, const Vector3d& b, double r) {
  const Vector3d ab = b - a;
  const double t =
      ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm() - r;
}
inline double sdf_shape(const sim::Shape& s, const Vector3d& p) {
  switch (s.kind) {
    case sim::ShapeKind::kBox:
      return sdf_box(p, s.extents / 2);
    case sim::ShapeKind::kSphere:
      return p.norm() - s.radius;
    case sim::ShapeKind::kCylinder: {
      const Eigen::Vector2d d(p.head<2>().norm() - s.radius, std::abs(p.z()) - s.length / 2);
      return std::min(d.maxCoeff(), 0.0) + d.cwiseMax(0.0).norm();
    }
    case sim::ShapeKind::kCapsule: {
      const double h = s.length / 2 - s.radius;
      return sdf_segment(p, Vector3d(0, 0, -h), Vector3d(0, 0, h), s.radius);
    }
  }
  return 1e9;
}
inline double sdf_link_shape(const robot::CollisionShape& shape, const Vector3d& p) {
  if (const auto* c = std::get_if<robot::Capsule>(&shape))
    return sdf_segment(p, c->from, c->to, c->radius);
  if (const auto* b = std::get_if<robot::Box>(&shape))
    return sdf_box(b->pose.inverse() * p, b->size / 2);
  const auto& s = std::get<robot::Sphere>(shape);
  return (p - s.centre).norm() - s.radius;
}

// ---- Figures for people ---------------------------------------------------------------

inline cv::Mat rgb_preview(const Image<std::uint32_t>& rgba) {
  cv::Mat out(rgba.height, rgba.width, CV_8UC3);
  for (int y = 0; y < rgba.height; ++y) {
    for (int x = 0; x < rgba.width; ++x) {
      const std::uint32_t c = rgba.at(x, y);
      out.at<cv::Vec3b>(y, x) =
          cv::Vec3b(static_cast<std::uint8_t>(c >> 16), static_cast<std::uint8_t>(c >> 8),
                    static_cast<std::uint8_t>(c));
    }
  }
  return out;
}

// Background dark gray, objects in distinct saturated colours, robot links in light grays.
inline cv::Mat mask_preview(const Image<std::uint32_t>& mask) {
  cv::Mat out(mask.height, mask.width, CV_8UC3);
  for (int y = 0; y < mask.height; ++y) {
    for (int x = 0; x < mask.width; ++x) {
      const std::uint32_t id = mask.at(x, y);
      if (id == 0 || id >= 1000) {
        const auto gray = static_cast<std::uint8_t>(id == 0 ? 40 : 150 + (id * 37) % 100);
        out.at<cv::Vec3b>(y, x) = cv::Vec3b(gray, gray, gray);
        continue;
      }
      const double hue = std::fmod(id * 0.618033988749895, 1.0) * 6;
      const auto channel = [&](double offset) {
        const double v = std::clamp(std::abs(std::fmod(hue + offset, 6.0) - 3.0) - 1.0, 0.0, 1.0);
        return static_cast<std::uint8_t>(55 + 200 * v);
      };
      out.at<cv::Vec3b>(y, x) = cv::Vec3b(channel(4), channel(2), channel(0));
    }
  }
  return out;
}

}  // namespace slamm::test_sim
