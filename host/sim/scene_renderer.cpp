#include "host/sim/scene_renderer.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "engine/texel_view.h"
#include "host/core/gpu_image.h"
#include "host/sim/head_camera.h"
#include "host/sim/sim_primitives.h"
#include "slamm_shaders/registry.h"

namespace slamm {
namespace {

std::size_t pixel_count(const Intrinsics& k) {
  return static_cast<std::size_t>(k.width) * static_cast<std::size_t>(k.height);
}

engine::Buffer per_pixel(engine::Context& c, const Intrinsics& k, const char* name) {
  return engine::Buffer(c, pixel_count(k) * 4, engine::MemoryIntent::DeviceLocal, name);
}

// The number of primitives and lights is fixed by the scene (poses change, the shapes do not).
std::size_t primitive_count(const RenderWorld& w) {
  return std::max<std::size_t>(1, w.shapes.size() + w.decals.size());
}
std::size_t light_count(const RenderWorld& w) {
  return std::max<std::size_t>(1, pack_lights(w).size());
}

template <class T>
void write_upload(const engine::Buffer& buffer, const std::vector<T>& values) {
  if (values.empty()) return;  // a scene without lights: the buffer keeps its one unused slot
  const auto bytes = buffer.mapped();
  std::memcpy(bytes.data(), values.data(), values.size() * sizeof(T));
  buffer.flush();
}

}  // namespace

SceneRenderer::SceneRenderer(engine::Context& context, sim::Scene scene, robot::RobotModel robot,
                             SceneRendererOptions options)
    : context_(context),
      scene_(std::move(scene)),
      robot_(std::move(robot)),
      options_(options),
      intrinsics_(camera_intrinsics(scene_.camera)),
      render_kernel_(context,
                     {&shaders::sim_render,
                      std::vector<engine::BindingType>(6, engine::BindingType::StorageBuffer),
                      sizeof(gpu::SimRenderPush),
                      {8, 8, 1},
                      {}}),
      noise_kernel_(context,
                    {&shaders::sim_depth_noise,
                     engine::texel_inputs(2, 2),
                     sizeof(gpu::SimNoisePush),
                     {64, 1, 1},
                     {}}),
      world_(world_of(initial_sim_state(scene_))),
      primitive_capacity_(primitive_count(world_)),
      light_capacity_(light_count(world_)),
      primitives_(context, primitive_capacity_ * sizeof(gpu::SimPrimitive),
                  engine::MemoryIntent::Upload, "sim primitives"),
      lights_(context, light_capacity_ * sizeof(gpu::SimLight), engine::MemoryIntent::Upload,
              "sim lights"),
      depth_ideal_(per_pixel(context, intrinsics_, "sim ideal depth")),
      rgba_(per_pixel(context, intrinsics_, "sim colour")),
      mask_(per_pixel(context, intrinsics_, "sim mask")),
      cos_view_(per_pixel(context, intrinsics_, "sim cos view")),
      depth_(per_pixel(context, intrinsics_, "sim depth")),
      depth_mm_(context, (pixel_count(intrinsics_) + 1) / 2 * 4, engine::MemoryIntent::DeviceLocal,
                "sim depth mm") {}

sim::Pose SceneRenderer::head_camera_pose(double head_pan) const {
  return slamm::head_camera_pose(scene_, robot_.head(), head_pan);
}

RenderWorld SceneRenderer::world_of(const SimState& state) const {
  RenderWorld world = build_render_world(scene_, robot_, state, options_.draw_robot);
  return options_.draw_scene ? world : robot_links_only(std::move(world));
}

void SceneRenderer::prepare(const SimState& state, const sim::Pose& T_world_camera) {
  world_ = world_of(state);
  const auto primitives = pack_primitives(world_);
  const auto lights = pack_lights(world_);
  // The scene fixes the counts; a mismatch would be a bug in build_render_world.
  if (primitives.size() > primitive_capacity_ || lights.size() > light_capacity_) {
    throw std::logic_error("simulated camera: the scene's primitive count changed between frames");
  }
  write_upload(primitives_, primitives);
  write_upload(lights_, lights);
  render_push_ = make_render_push(world_, intrinsics_, T_world_camera);
  noise_push_ = make_noise_push(scene_.camera, scene_.seed, state.frame_index);
  T_world_camera_ = T_world_camera;
}

void SceneRenderer::record(engine::Stream& s) const {
  const auto w = static_cast<std::uint32_t>(intrinsics_.width),
             h = static_cast<std::uint32_t>(intrinsics_.height);
  s.time("sim render", [&] {
    s.dispatch_2d(render_kernel_, {primitives_, lights_, depth_ideal_, rgba_, mask_, cos_view_},
                  render_push_, w, h);
    s.barrier();
  });
  s.time("sim noise", [&] {
    const std::uint64_t pairs = (pixel_count(intrinsics_) + 1) / 2;
    s.dispatch(noise_kernel_, {depth_ideal_.texels(VK_FORMAT_R32_SFLOAT), cos_view_.texels(VK_FORMAT_R32_SFLOAT), depth_, depth_mm_}, noise_push_,
               engine::groups_for_count(pairs, noise_kernel_.local_size()[0]));
    s.barrier();
  });
}

SimFrame SceneRenderer::read_back() const {
  const int w = intrinsics_.width, h = intrinsics_.height;
  SimFrame f;
  f.intrinsics = intrinsics_;
  f.T_world_camera = T_world_camera_;
  f.depth_ideal = download_image<float>(context_, depth_ideal_, w, h);
  f.depth = download_image<float>(context_, depth_, w, h);
  f.rgba = download_image<std::uint32_t>(context_, rgba_, w, h);
  f.mask = download_image<std::uint32_t>(context_, mask_, w, h);
  f.cos_view = download_image<float>(context_, cos_view_, w, h);
  // Two pixels per word, the first in the low half: on a little-endian host that is exactly a
  // uint16 array, padded by one pixel when the count is odd.
  static_assert(std::endian::native == std::endian::little);
  std::vector<std::uint16_t> mm(static_cast<std::size_t>(depth_mm_.size() / 2));
  engine::download_bytes(context_, depth_mm_, std::as_writable_bytes(std::span<std::uint16_t>(mm)));
  mm.resize(pixel_count(intrinsics_));
  f.depth_mm.width = w;
  f.depth_mm.height = h;
  f.depth_mm.pixels = std::move(mm);
  return f;
}

SimFrame SceneRenderer::render(const SimState& state, const sim::Pose& T_world_camera) {
  prepare(state, T_world_camera);
  engine::Stream s(context_);
  s.begin();
  record(s);
  s.submit_and_wait();
  return read_back();
}

}  // namespace slamm
