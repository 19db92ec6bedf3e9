// The figure of a mesh from around it (host/mesh/mesh_views.h): an analytic sphere fills the
// disc its bounding box predicts in every view, lit squarely in its middle; the nearer of two
// overlapping triangles shows whichever is drawn first; an empty mesh gives black views.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <opencv2/core.hpp>

#include "host/mesh/marching_cubes.h"
#include "host/mesh/mesh_views.h"
#include "tests/support/seed.h"
#include "tests/support/sphere_grid.h"

namespace slamm {
namespace {

TEST(MeshViews, ASphereFillsItsDiscInEveryViewLitSquarelyInTheMiddle) {
  std::mt19937 rng(test::fresh_seed());
  const test::Sphere s = test::make_sphere(rng, 64, 0.25);
  Mesh mesh = marching_cubes(s.grid);
  ASSERT_FALSE(mesh.empty());
  for (auto& c : mesh.colours) c = glm::u8vec4(255, 0, 0, 255);  // red
  const MeshViewOptions o{.size = 200, .elevation_deg = 25, .views = 4};
  const cv::Mat3b views = mesh_views(mesh, o);
  ASSERT_EQ(views.rows, 200);
  ASSERT_EQ(views.cols, 800);
  // The mesh's bounds are the sphere's cube: half-diagonal sqrt(3) r spans 90 % of a view.
  const double disc_px = 0.9 * o.size / (2 * std::sqrt(3.0));
  for (int k = 0; k < o.views; ++k) {
    const cv::Mat3b view = views.colRange(k * o.size, (k + 1) * o.size);
    int filled = 0;
    for (int y = 0; y < view.rows; ++y) {
      for (int x = 0; x < view.cols; ++x) {
        const cv::Vec3b& p = view(y, x);
        EXPECT_EQ(p[0], 0);  // nothing but red: blue and green stay 0
        EXPECT_EQ(p[1], 0);
        filled += p[2] > 0;
      }
    }
    EXPECT_NEAR(filled, std::numbers::pi * disc_px * disc_px, 0.04 * std::numbers::pi * disc_px * disc_px) << "view " << k;
    EXPECT_GT(view(o.size / 2, o.size / 2)[2], 240) << "the middle faces the viewer";
  }
}

TEST(MeshViews, TheNearerOfTwoOverlappingTrianglesShows) {
  // Two triangles parallel to the frame's y-z plane, seen from +x (azimuth 0, no elevation):
  // the one at x = 0.1 is nearer the viewer than the one at x = -0.1, drawn first or last.
  for (const bool near_first : {true, false}) {
    Mesh mesh;
    const auto add = [&](float x, glm::u8vec4 c) {
      const auto base = static_cast<std::uint32_t>(mesh.positions.size());
      mesh.positions.insert(mesh.positions.end(), {{x, -0.5f, -0.5f}, {x, 0.5f, -0.5f}, {x, 0.0f, 0.5f}});
      mesh.colours.insert(mesh.colours.end(), {c, c, c});
      mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2});
    };
    const glm::u8vec4 green(0, 255, 0, 255), blue(0, 0, 255, 255);
    if (near_first) add(0.1f, green);
    add(-0.1f, blue);
    if (!near_first) add(0.1f, green);
    const cv::Mat3b view = mesh_views(mesh, {.size = 100, .elevation_deg = 0, .views = 1});
    const cv::Vec3b middle = view(50, 50);
    EXPECT_GT(middle[1], 200) << (near_first ? "near drawn first" : "near drawn last");
    EXPECT_EQ(middle[0], 0);
  }
}

TEST(MeshViews, AnEmptyMeshGivesBlackViews) {
  const cv::Mat3b views = mesh_views(Mesh{}, {.size = 50, .views = 2});
  ASSERT_EQ(views.cols, 100);
  EXPECT_EQ(cv::countNonZero(views.reshape(1)), 0);
}

}  // namespace
}  // namespace slamm
