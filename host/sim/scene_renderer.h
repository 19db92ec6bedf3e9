// The simulated head camera on the GPU (shaders/sim/render.comp, then
// shaders/sim/depth_noise.comp): from the scene, the objects' world poses (the physics world) and
// the robot's joint state, it builds the primitive buffer, ray-traces RGB, ideal depth and the
// instance mask, applies the scene's Kinect-like depth noise, and reads the frame back - depth both
// in float metres and in the data sets' uint16 millimetres.
//
// Mask ids (shaders/include/sim_render.h): 0 = floor, table and misses; 1..N = the scene's
// objects in order (object_mask_id); 500 + d = decal d of the scene, where it shows on the table
// top (decal_mask_id); 1000 + l = robot link l of the description (robot_mask_id). The mask and the ideal depth are ground truth: noise drops depth readings,
// never mask pixels.
//
// One frame at a time: prepare() writes host-visible buffers the GPU reads, so the previous
// frame's submission must have completed (render() does all steps and waits).
#pragma once

#include <cstdint>

#include "engine/buffer.h"
#include "engine/context.h"
#include "engine/kernel.h"
#include "engine/stream.h"
#include "host/core/image.h"
#include "host/core/intrinsics.h"
#include "host/sim/render_world.h"
#include "robot/kinematics/robot_model.h"
#include "robot/sim/scene.h"
#include "sim_render.h"

namespace slamm {

struct SimFrame {
  Intrinsics intrinsics;
  sim::Pose T_world_camera = sim::Pose::Identity();
  Image<float> depth_ideal;       // camera z, metres, noise-free and unclipped (0 = no surface)
  Image<float> depth;             // after the noise model and the sensor's range (0 = no reading)
  Image<std::uint16_t> depth_mm;  // `depth` rounded to millimetres
  Image<std::uint32_t> rgba;      // RGBA8, R in the low byte
  Image<std::uint32_t> mask;      // instance ids
  Image<float> cos_view;          // |cos| of the angle between surface normal and view ray
};

struct SceneRendererOptions {
  bool draw_robot = true;  // false: only the floor, table and objects
  bool draw_scene = true;  // false: only the robot (its self-mask; render_world.h robot_links_only)
};

class SceneRenderer {
 public:
  // The image size, intrinsics, noise settings and seed come from scene.camera and scene.seed.
  SceneRenderer(engine::Context& context, sim::Scene scene, robot::RobotModel robot,
                SceneRendererOptions options = {});

  const sim::Scene& scene() const noexcept { return scene_; }
  const Intrinsics& intrinsics() const noexcept { return intrinsics_; }
  // T_world_camera of the head camera at a head pan angle (host/sim/head_camera.h).
  sim::Pose head_camera_pose(double head_pan) const;

  // Fills the primitive buffer and push constants for one frame. Throws std::invalid_argument
  // when the state does not have one pose per scene object.
  void prepare(const SimState& state, const sim::Pose& T_world_camera);
  void prepare(const SimState& state) { prepare(state, head_camera_pose(state.robot.head_pan)); }
  // Records both passes (timing scopes "sim render" and "sim noise") and a barrier after them.
  void record(engine::Stream& stream) const;
  // Blocking read-back of the frame last recorded (after its submission completed).
  SimFrame read_back() const;

  // prepare + record + submit + wait + read_back.
  SimFrame render(const SimState& state, const sim::Pose& T_world_camera);
  SimFrame render(const SimState& state) {
    return render(state, head_camera_pose(state.robot.head_pan));
  }

  // What prepare() renders of a state, as the options say.
  RenderWorld world_of(const SimState& state) const;
  // The world of the last prepare(), for the CPU reference.
  const RenderWorld& world() const noexcept { return world_; }

  // Device outputs, for pipelines that consume the frame on the GPU.
  const engine::Buffer& depth_mm() const noexcept {
    return depth_mm_;
  }                                                                // packed uint16, 2 px per word
  const engine::Buffer& depth() const noexcept { return depth_; }  // float metres, noisy
  const engine::Buffer& rgba() const noexcept { return rgba_; }
  const engine::Buffer& mask() const noexcept { return mask_; }

 private:
  engine::Context& context_;
  sim::Scene scene_;
  robot::RobotModel robot_;
  SceneRendererOptions options_;
  Intrinsics intrinsics_;
  engine::Kernel render_kernel_;
  engine::Kernel noise_kernel_;
  RenderWorld world_;
  std::size_t primitive_capacity_ = 0;
  std::size_t light_capacity_ = 0;
  engine::Buffer primitives_;  // Upload: written by prepare(), read by the render pass
  engine::Buffer lights_;      // Upload
  engine::Buffer depth_ideal_, rgba_, mask_, cos_view_, depth_, depth_mm_;
  gpu::SimRenderPush render_push_{};
  gpu::SimNoisePush noise_push_{};
  sim::Pose T_world_camera_ = sim::Pose::Identity();
};

}  // namespace slamm
