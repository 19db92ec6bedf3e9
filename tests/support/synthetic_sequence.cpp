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

// The first hit along origin + t dir (t is camera z: dir has camera-z component 1) with the
// floor, the wall or a sphere, intersected in closed form; 0 for none. (Sphere tracing took
// hundreds of steps on rays grazing the floor and gave up, and its fallback - the wall plane,
// below the floor - put phantom, view-dependent points into the data.)
double first_hit(const Scene& scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) {
  double best = 0;
  const auto keep = [&](double t) {
    if (t > 1e-6 && (best == 0 || t < best)) best = t;
  };
  if (dir.y() > 0) keep((0.3 - origin.y()) / dir.y());
  if (dir.z() > 0) keep((2.2 - origin.z()) / dir.z());
  for (const auto& sphere : scene.spheres) {
    const Eigen::Vector3d oc = origin - sphere.c;
    const double a = dir.squaredNorm(), b = dir.dot(oc), c = oc.squaredNorm() - sphere.r * sphere.r;
    const double disc = b * b - a * c;
    if (disc >= 0) keep((-b - std::sqrt(disc)) / a);
  }
  return best;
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
        const double z = first_hit(scene, pose.translation(), dir);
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
