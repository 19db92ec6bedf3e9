#include "robot/sim/scene_checks.h"

#include <fmt/format.h>

#include <map>

#include "robot/sim/scene_error.h"
#include "robot/sim/shape_geometry.h"

namespace slamm::sim {
namespace {

// Clearance Baxter's pedestal needs from the table edge (its footprint is about 0.6 m wide).
constexpr double kPedestalRadius = 0.3;

// How far a point set reaches past the table's edges, by direction; empty when inside.
struct Overhang {
  double amount = 0;
  const char* edge = "";
};

void note(Overhang& worst, double amount, const char* edge) {
  if (amount > worst.amount) worst = {amount, edge};
}

Overhang object_overhang(const Table& table, const SceneObject& object) {
  const Eigen::Matrix3d R = table.T_world_table.linear();
  const Eigen::Vector3d centre = table.T_world_table.translation();
  Overhang worst;
  for (const Part& part : object.parts) {
    const Pose T = object.T_world_object * part.T_object_part;
    for (int axis = 0; axis < 2; ++axis) {
      const Eigen::Vector3d u = R.col(axis);
      const double hi = (support_point(part.shape, T, u) - centre).dot(u);
      const double lo = (support_point(part.shape, T, -u) - centre).dot(u);
      const double half = table.size[axis] / 2;
      note(worst, hi - half, axis == 0 ? "+x" : "+y");
      note(worst, -half - lo, axis == 0 ? "-x" : "-y");
    }
  }
  return worst;
}

Overhang decal_overhang(const Table& table, const Decal& decal) {
  Overhang worst;
  const Pose T_table_decal = table.T_world_table.inverse() * decal.T_world_decal;
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      const Eigen::Vector3d corner =
          T_table_decal * Eigen::Vector3d(sx * decal.size.x() / 2, sy * decal.size.y() / 2, 0);
      note(worst, corner.x() - table.size.x() / 2, "+x");
      note(worst, -table.size.x() / 2 - corner.x(), "-x");
      note(worst, corner.y() - table.size.y() / 2, "+y");
      note(worst, -table.size.y() / 2 - corner.y(), "-y");
    }
  }
  return worst;
}

std::string overhang_problem(const Overhang& o) {
  return fmt::format("off the table: reaches {:.1f} cm past its {} edge", o.amount * 100, o.edge);
}

bool objects_intersect(const SceneObject& a, const SceneObject& b) {
  for (const Part& pa : a.parts) {
    for (const Part& pb : b.parts) {
      if (shapes_intersect(pa.shape, a.T_world_object * pa.T_object_part, pb.shape,
                           b.T_world_object * pb.T_object_part)) {
        return true;
      }
    }
  }
  return false;
}

}  // namespace

void check_scene(const Scene& scene) {
  const auto fail = [&](const std::string& path, const std::string& problem) {
    throw SceneError(scene.source, path, problem);
  };
  std::map<std::string, std::string> names;  // name -> key path of its first use
  const auto claim = [&](const std::string& name, const std::string& path) {
    const auto [it, fresh] = names.emplace(name, path);
    if (!fresh) fail(path + ".name", fmt::format("'{}' is already used by {}", name, it->second));
  };

  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const std::string path = fmt::format("objects[{}]", i);
    claim(o.name, path);
    if (const Overhang oh = object_overhang(scene.table, o); oh.amount > 0) {
      fail(path + ".pose.position", overhang_problem(oh));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (objects_intersect(scene.objects[j], o)) {
        fail(path + ".pose", fmt::format("'{}' interpenetrates objects[{}] ('{}')", o.name, j,
                                         scene.objects[j].name));
      }
    }
  }
  for (std::size_t i = 0; i < scene.decals.size(); ++i) {
    const std::string path = fmt::format("decals[{}]", i);
    claim(scene.decals[i].name, path);
    if (const Overhang oh = decal_overhang(scene.table, scene.decals[i]); oh.amount > 0) {
      fail(path + ".pose.position", overhang_problem(oh));
    }
  }

  const Eigen::Vector3d torso_in_table =
      scene.table.T_world_table.inverse() * scene.T_world_torso.translation();
  if (std::abs(torso_in_table.x()) < scene.table.size.x() / 2 + kPedestalRadius &&
      std::abs(torso_in_table.y()) < scene.table.size.y() / 2 + kPedestalRadius) {
    fail("robot.torso_pose.position",
         fmt::format("Baxter's pedestal (radius {} m) would stand in the table", kPedestalRadius));
  }
}

}  // namespace slamm::sim
