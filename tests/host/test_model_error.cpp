// surface_error and surface_coverage against meshes made from the true surface itself, on a box
// at a fresh random pose: the whole surface is covered side by side with no error; a face
// taken away leaves its side (and only its side) uncovered, the bottom's too; the mesh's own
// frame is applied.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "host/pipeline/model_error.h"
#include "robot/sim/shape_sdf.h"
#include "tests/support/seed.h"

namespace slamm {
namespace {

struct BoxCase {
  sim::SceneObject box;
  Pose sim_from_mesh;
  std::size_t face_side;  // the side (east, north, west, south) the box's +x face looks to
};

BoxCase random_box(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  BoxCase c;
  sim::Part part;
  part.shape.kind = sim::ShapeKind::kBox;
  part.shape.extents = {0.06 + 0.05 * u(rng), 0.05 + 0.04 * u(rng), 0.04 + 0.04 * u(rng)};
  c.box.name = "box";
  c.box.parts.push_back(part);
  // Yawed within 30 degrees of a quarter turn, so that each face's normal is well inside a side.
  c.face_side = static_cast<std::size_t>(4 * u(rng)) % 4;
  const double yaw = (90.0 * static_cast<double>(c.face_side) + 60 * (u(rng) - 0.5)) * std::numbers::pi / 180;
  c.box.T_world_object = Eigen::Translation3d(u(rng), u(rng), 0.8) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  c.sim_from_mesh = Eigen::Translation3d(u(rng), u(rng), u(rng)) *
                    Eigen::AngleAxisd(2 * std::numbers::pi * u(rng), Eigen::Vector3d(u(rng), u(rng), 1).normalized());
  return c;
}

// Vertices on the true surface every millimetre, in the mesh's frame; those `drop` refuses
// (given the point in the object's frame) left out.
template <class Drop>
Mesh surface_mesh(const BoxCase& c, Drop drop) {
  const Eigen::Vector3d h = c.box.parts[0].shape.extents / 2 + Eigen::Vector3d::Constant(0.002);
  Mesh mesh;
  const double step = 0.001;
  for (double z = -h.z(); z <= h.z(); z += step) {
    for (double y = -h.y(); y <= h.y(); y += step) {
      for (double x = -h.x(); x <= h.x(); x += step) {
        const Eigen::Vector3d p_object(x, y, z);
        if (std::abs(sim::signed_distance(c.box.parts[0].shape, p_object)) > step / 2 || drop(p_object)) continue;
        const Eigen::Vector3d p = c.sim_from_mesh.inverse() * (c.box.T_world_object * p_object);
        mesh.positions.emplace_back(p.x(), p.y(), p.z());
      }
    }
  }
  return mesh;
}

TEST(ModelError, TheTrueSurfaceIsCoveredOnEverySideWithNoError) {
  std::mt19937 rng(test::fresh_seed());
  const BoxCase c = random_box(rng);
  const Mesh mesh = surface_mesh(c, [](const Eigen::Vector3d&) { return false; });
  const auto e = surface_error(mesh, c.sim_from_mesh, c.box, c.box.T_world_object);
  ASSERT_TRUE(e.has_value());
  EXPECT_LT(e->mean_mm, 0.5);
  EXPECT_LT(e->p90_mm, 0.6);
  const SurfaceCoverage s = surface_coverage(mesh, c.sim_from_mesh, c.box, c.box.T_world_object);
  EXPECT_GT(s.all, 0.99);
  EXPECT_GT(s.least_side(), 0.99);
  EXPECT_GT(s.top, 0.99);
  EXPECT_GT(s.bottom, 0.99);
  // Measured where the object truly is: the box moved 1 cm along each of its axes is covered
  // only where its faces cross the mesh's.
  const Pose off = c.box.T_world_object * Eigen::Translation3d(0.01, 0.01, 0.01);
  EXPECT_LT(surface_coverage(mesh, c.sim_from_mesh, c.box, off).all, 0.2);
  EXPECT_GT(surface_error(mesh, c.sim_from_mesh, c.box, off)->mean_mm, 5);
}

TEST(ModelError, AFaceNeverSeenLeavesItsSideUncovered) {
  std::mt19937 rng(test::fresh_seed());
  const BoxCase c = random_box(rng);
  const double face = c.box.parts[0].shape.extents.x() / 2;
  const Mesh mesh = surface_mesh(c, [&](const Eigen::Vector3d& p) { return p.x() > face - 0.0015; });
  const SurfaceCoverage s = surface_coverage(mesh, c.sim_from_mesh, c.box, c.box.T_world_object);
  for (std::size_t side = 0; side < 4; ++side) {
    if (side == c.face_side) {
      // Only a strip as wide as the coverage radius along the face's edges counts.
      EXPECT_LT(s.sides[side], 0.35) << "side " << side;
    } else {
      EXPECT_GT(s.sides[side], 0.99) << "side " << side;
    }
  }
  EXPECT_EQ(s.least_side(), s.sides[c.face_side]);
  EXPECT_GT(s.top, 0.99);
  EXPECT_GT(s.bottom, 0.99);
  EXPECT_LT(s.all, 0.95);
}

// The underside, which an object standing on the table never shows, is measured on its own
// and left out of `all`.
TEST(ModelError, AnUnseenBottomIsMeasuredApartFromTheRest) {
  std::mt19937 rng(test::fresh_seed());
  const BoxCase c = random_box(rng);
  const double bottom = -c.box.parts[0].shape.extents.z() / 2;
  const Mesh mesh = surface_mesh(c, [&](const Eigen::Vector3d& p) { return p.z() < bottom + 0.0015; });
  const SurfaceCoverage s = surface_coverage(mesh, c.sim_from_mesh, c.box, c.box.T_world_object);
  EXPECT_LT(s.bottom, 0.35);
  EXPECT_GT(s.all, 0.99);
  EXPECT_GT(s.least_side(), 0.99);
  EXPECT_GT(s.top, 0.99);
}

}  // namespace
}  // namespace slamm
