// What the simulated head camera sees, as placed analytic shapes in the world frame (double
// precision): the floor, the table's boxes, every part of every object at its current pose, and
// the robot's link collision shapes posed by forward kinematics, plus the decals and lights.
// The GPU renderer packs this into its primitive buffer (sim_primitives.h) and the CPU
// reference (render_reference.h) intersects it directly, so both see the same world.
#pragma once

#include <cstdint>
#include <vector>

#include "robot/kinematics/forward_kinematics.h"
#include "robot/kinematics/robot_model.h"
#include "robot/sim/scene.h"

namespace slamm {

// Everything about the world that changes from frame to frame.
struct SimState {
  std::vector<sim::Pose>
      object_poses;         // T_world_object in the scene's order (PhysicsWorld::object_poses())
  robot::RobotState robot;  // arm and gripper joints, head pan
  std::uint32_t frame_index = 0;  // with the scene seed, picks the depth noise
};

// The scene as parsed (objects at their initial poses), both arms in Baxter's neutral pose,
// head pan 0, frame 0.
SimState initial_sim_state(const sim::Scene& scene);

enum class RenderShapeKind { box, cylinder, sphere, capsule, plane };

// One convex primitive centred on its frame's origin (cylinders and capsules along local z; a
// plane is the half-space z <= 0 of its frame).
struct RenderShape {
  RenderShapeKind kind = RenderShapeKind::box;
  sim::Pose T_world_shape = sim::Pose::Identity();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box
  double radius = 0;                                       // cylinder, sphere, capsule
  double half_length = 0;  // cylinder: half height; capsule: half its axis segment (no caps)
  std::uint32_t id = 0;    // instance mask id (shaders/include/sim_render.h)
  sim::Appearance appearance;
  bool decal_target = false;  // the table top: decals recolour its upper face
};

struct RenderDecal {
  sim::Pose T_world_decal = sim::Pose::Identity();
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();
  sim::Appearance appearance;
  std::uint32_t id = 0;  // instance mask id where it shows (decal_mask_id)
};

struct RenderWorld {
  std::vector<RenderShape> shapes;
  std::vector<RenderDecal> decals;  // in the scene's order; later ones lie on top
  std::vector<sim::Light> lights;
  std::uint64_t seed = 0;  // the scene seed (noise textures, depth noise)
};

// Mask id of object i (0-based, the scene's order), of decal d (the scene's decal order) and of
// robot link l (description order).
std::uint32_t object_mask_id(std::size_t object);
std::uint32_t decal_mask_id(std::size_t decal);
std::uint32_t robot_mask_id(std::size_t link);

// Throws std::invalid_argument when state.object_poses does not have one pose per object.
// draw_robot = false leaves the robot out (views where only the table-top matters).
RenderWorld build_render_world(const sim::Scene& scene, const robot::RobotModel& robot,
                               const SimState& state, bool draw_robot = true);

// Only the robot's links of `world`: no floor, table, objects or decals. Rendered, its mask is
// the robot's self-mask from its known joint state (what motion verification leaves out).
RenderWorld robot_links_only(RenderWorld world);

// The floor colour: MuJoCo's floor geom (robot/sim/mjcf_writer.cpp) is 0.4 gray too.
inline constexpr float kFloorGray = 0.4f;

}  // namespace slamm
