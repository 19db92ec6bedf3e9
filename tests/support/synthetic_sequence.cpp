#include "tests/support/synthetic_sequence.h"

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>
#include <numbers>

#include "tests/support/analytic_scene.h"

namespace slamm::test {
namespace {

// Fixed spheres (not random: the sequence is a regression scene) on the floor y = 0.3, and a
// wall at z = 2.2.
Scene fixed_scene() {
  Scene s;
  s.spheres = {{{-0.3, 0.15, 1.1}, 0.15}, {{0.25, 0.2, 1.3}, 0.1}, {{0.0, 0.12, 1.7}, 0.18}};
  return s;
}

double wall_depth(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) {
  return dir.z() > 0 ? (2.2 - origin.z()) / dir.z() : -1;
}

}  // namespace

SyntheticSequence write_synthetic_sequence(const std::filesystem::path& folder, int frames, double step,
                                           double step_deg, int width, int height) {
  std::filesystem::create_directories(folder);
  SyntheticSequence seq;
  seq.intrinsics = {0.9f * static_cast<float>(width), 0.9f * static_cast<float>(width),
                    0.5f * static_cast<float>(width) - 0.5f, 0.5f * static_cast<float>(height) - 0.5f, width, height};
  const auto& k = seq.intrinsics;
  std::ofstream(folder / "camera-intrinsics.txt") << fmt::format("{} 0 {}\n0 {} {}\n0 0 1\n", k.fx, k.cx, k.fy, k.cy);
  const Scene scene = fixed_scene();
  for (int f = 0; f < frames; ++f) {
    // A gentle arc: sideways and forward, yawing and pitching a little.
    const double s = f * step, a = f * step_deg * std::numbers::pi / 180.0;
    Pose pose = Pose::Identity();
    pose.linear() = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.3 * a, Eigen::Vector3d::UnitX()))
                        .toRotationMatrix();
    pose.translation() = Eigen::Vector3d(s, -0.2 * s, 0.3 * s);
    seq.world_from_camera.push_back(pose);
    cv::Mat depth(height, width, CV_16UC1), colour(height, width, CV_8UC3);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const Eigen::Vector3d ray_c((x - double{k.cx}) / double{k.fx}, (y - double{k.cy}) / double{k.fy}, 1.0);
        const Eigen::Vector3d dir = pose.linear() * ray_c;  // world direction with camera z = 1
        // March the exact SDF along the ray (sphere tracing) in camera-z units.
        double t = 0.2, z = 0;
        for (int it = 0; it < 200 && t < 4.0; ++it) {
          const Eigen::Vector3d p = pose.translation() + t * dir;
          const double d = std::min(scene.sdf(p), 2.2 - p.z());
          if (d < 1e-5) {
            z = t;
            break;
          }
          t += d / dir.norm();
        }
        if (z == 0) {
          const double w = wall_depth(pose.translation(), dir);
          z = w > 0 ? w : 0;
        }
        const Eigen::Vector3d p = pose.translation() + z * dir;
        depth.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(std::lround(z * 1000.0));
        const double shade = 0.5 + 0.35 * std::sin(p.x() * 23.0) * std::cos(p.z() * 19.0 + p.y() * 17.0);
        const auto v = static_cast<std::uint8_t>(std::lround(255.0 * shade));
        colour.at<cv::Vec3b>(y, x) = {static_cast<std::uint8_t>(255 - v), v, v};
      }
    }
    const std::string id = fmt::format("{:06d}", f);
    cv::imwrite((folder / ("frame-" + id + ".depth.png")).string(), depth);
    cv::imwrite((folder / ("frame-" + id + ".color.png")).string(), colour);
    std::ofstream pose_file(folder / ("frame-" + id + ".pose.txt"));
    const Eigen::Matrix4d m = pose.matrix();
    for (int r = 0; r < 4; ++r) pose_file << fmt::format("{:.9f} {:.9f} {:.9f} {:.9f}\n", m(r, 0), m(r, 1), m(r, 2), m(r, 3));
  }
  return seq;
}

}  // namespace slamm::test
