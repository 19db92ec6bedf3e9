#include "host/sim/render_world.h"

#include <fmt/format.h>

#include <stdexcept>
#include <type_traits>
#include <variant>

#include "host/sim/robot_appearance.h"
#include "robot/sim/shape_geometry.h"
#include "sim_render.h"

namespace slamm {
namespace {

RenderShape from_scene_shape(const sim::Shape& shape, const sim::Pose& T_world_shape,
                             std::uint32_t id, const sim::Appearance& appearance) {
  RenderShape s;
  s.T_world_shape = T_world_shape;
  s.id = id;
  s.appearance = appearance;
  switch (shape.kind) {
    case sim::ShapeKind::kBox:
      s.kind = RenderShapeKind::box;
      s.half_extents = shape.extents / 2;
      break;
    case sim::ShapeKind::kCylinder:
      s.kind = RenderShapeKind::cylinder;
      s.radius = shape.radius;
      s.half_length = shape.length / 2;
      break;
    case sim::ShapeKind::kSphere:
      s.kind = RenderShapeKind::sphere;
      s.radius = shape.radius;
      break;
    case sim::ShapeKind::kCapsule:
      // The scene's capsule length runs end to end, caps included.
      s.kind = RenderShapeKind::capsule;
      s.radius = shape.radius;
      s.half_length = shape.length / 2 - shape.radius;
      break;
  }
  return s;
}

// One collision shape of a link placed at T_world_link.
RenderShape from_link_shape(const robot::CollisionShape& shape, const sim::Pose& T_world_link,
                            std::uint32_t id, const sim::Appearance& appearance) {
  RenderShape s;
  s.id = id;
  s.appearance = appearance;
  std::visit(
      [&](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, robot::Capsule>) {
          const Eigen::Vector3d axis = c.to - c.from;
          sim::Pose local = sim::Pose::Identity();
          local.translation() = (c.from + c.to) / 2;
          if (axis.norm() > 0)
            local.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis)
                                 .toRotationMatrix();
          s.kind = RenderShapeKind::capsule;
          s.radius = c.radius;
          s.half_length = axis.norm() / 2;
          s.T_world_shape = T_world_link * local;
        } else if constexpr (std::is_same_v<T, robot::Box>) {
          s.kind = RenderShapeKind::box;
          s.half_extents = c.size / 2;
          s.T_world_shape = T_world_link * c.pose;
        } else {
          s.kind = RenderShapeKind::sphere;
          s.radius = c.radius;
          s.T_world_shape = T_world_link * Eigen::Translation3d(c.centre);
        }
      },
      shape);
  return s;
}

}  // namespace

SimState initial_sim_state(const sim::Scene& scene) {
  SimState state;
  for (const auto& o : scene.objects) state.object_poses.push_back(o.T_world_object);
  state.robot.left = robot::baxter_neutral_configuration();
  state.robot.right = robot::baxter_neutral_configuration();
  return state;
}

std::uint32_t object_mask_id(std::size_t object) { return static_cast<std::uint32_t>(object + 1); }
std::uint32_t decal_mask_id(std::size_t decal) {
  return SLAMM_SIM_DECAL_ID_BASE + static_cast<std::uint32_t>(decal);
}
std::uint32_t robot_mask_id(std::size_t link) {
  return SLAMM_SIM_ROBOT_ID_BASE + static_cast<std::uint32_t>(link);
}

RenderWorld build_render_world(const sim::Scene& scene, const robot::RobotModel& robot,
                               const SimState& state, bool draw_robot) {
  if (state.object_poses.size() != scene.objects.size()) {
    throw std::invalid_argument(
        fmt::format("simulated camera: {} object poses given for the {} objects of {}",
                    state.object_poses.size(), scene.objects.size(), scene.source));
  }
  RenderWorld world;
  world.seed = scene.seed;
  world.lights = scene.lights;

  RenderShape floor;
  floor.kind = RenderShapeKind::plane;
  floor.appearance.color = sim::Rgb::Constant(kFloorGray);
  world.shapes.push_back(floor);

  const auto boxes = sim::table_boxes(scene.table);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    RenderShape box;
    box.kind = RenderShapeKind::box;
    box.half_extents = boxes[i].extents / 2;
    box.T_world_shape = boxes[i].T_world_box;
    box.appearance = scene.table.appearance;
    box.decal_target = i == 0;  // table_boxes() lists the top slab first
    world.shapes.push_back(box);
  }

  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    for (const auto& part : scene.objects[i].parts) {
      world.shapes.push_back(from_scene_shape(part.shape,
                                              state.object_poses[i] * part.T_object_part,
                                              object_mask_id(i), part.appearance));
    }
  }

  if (draw_robot) {
    const auto links = robot::link_poses(robot, state.robot);
    const auto& description = robot.description();
    for (std::size_t l = 0; l < description.links.size(); ++l) {
      const auto appearance = robot_link_appearance(description.links[l].name);
      for (const auto& shape : description.links[l].collision) {
        world.shapes.push_back(
            from_link_shape(shape, scene.T_world_torso * links[l], robot_mask_id(l), appearance));
      }
    }
  }

  for (std::size_t i = 0; i < scene.decals.size(); ++i) {
    const auto& d = scene.decals[i];
    world.decals.push_back({d.T_world_decal, d.size / 2, d.appearance, decal_mask_id(i)});
  }
  return world;
}

RenderWorld robot_links_only(RenderWorld world) {
  std::erase_if(world.shapes, [](const RenderShape& s) { return s.id < robot_mask_id(0); });
  world.decals.clear();
  return world;
}

}  // namespace slamm
