#include "host/pipeline/sim_job.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <opencv2/core/mat.hpp>
#include <opencv2/imgproc.hpp>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <future>
#include <limits>
#include <stdexcept>

#include "host/core/input_error.h"
#include "host/io/atomic_file.h"
#include "host/io/frame_folder.h"
#include "host/io/image_io.h"
#include "host/pipeline/command_queue.h"
#include "host/sim/render_world.h"
#include "robot/hardware/sim_robot.h"
#include "robot/planning/planning_scene.h"
#include "robot/sim/scene_parser.h"
#include "robot/sim/shape_geometry.h"
#if SLAMM_WITH_ROS
#include "host/pipeline/sim_frame_view.h"
#include "robot/ros/rgbd_bag.h"
#endif

namespace slamm {
namespace {

using robot::Side;

constexpr double kExploreAmplitude = 0.3;  // rad of head pan either side of straight ahead
constexpr int kSettleFrames = 20;          // 1 s after the last command
constexpr int kMaxFrames = 20000;          // a script that never ends (it cannot, but cap it)

const char* shape_name(sim::ShapeKind k) {
  switch (k) {
    case sim::ShapeKind::kBox: return "box";
    case sim::ShapeKind::kCylinder: return "cylinder";
    case sim::ShapeKind::kSphere: return "sphere";
    case sim::ShapeKind::kCapsule: return "capsule";
  }
  return "unknown";
}

nlohmann::json shape_size(const sim::Shape& s) {
  switch (s.kind) {
    case sim::ShapeKind::kBox: return {s.extents.x(), s.extents.y(), s.extents.z()};
    case sim::ShapeKind::kCylinder: return {{"radius", s.radius}, {"height", s.length}};
    case sim::ShapeKind::kSphere: return {{"radius", s.radius}};
    case sim::ShapeKind::kCapsule: return {{"radius", s.radius}, {"length", s.length}};
  }
  return nullptr;
}

nlohmann::json rgb(const sim::Rgb& c) { return {c.x(), c.y(), c.z()}; }

// x y z qw qx qy qz
nlohmann::json pose_json(const sim::Pose& T) {
  const Eigen::Quaterniond q(T.linear());
  const Eigen::Vector3d t = T.translation();
  return {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()};
}

nlohmann::json vec_json(const robot::JointVector& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

nlohmann::json state_json(const robot::RobotState& s) {
  return {{"left", vec_json(s.left)},
          {"right", vec_json(s.right)},
          {"head_pan", s.head_pan},
          {"gripper", {s.gripper[0], s.gripper[1]}}};
}

}  // namespace

SimScript parse_sim_script(const std::string& text) {
  SimScript s;
  const auto named = [&](std::string_view prefix, SimScript::Kind kind) {
    if (text.rfind(prefix, 0) != 0) return false;
    s.kind = kind;
    s.object = text.substr(prefix.size());
    if (s.object.empty()) {
      throw InputError("--script", fmt::format("'{}' needs an object name ({}NAME)", text, prefix));
    }
    return true;
  };
  if (text == "explore") {
    s.kind = SimScript::Kind::explore;
  } else if (text == "demo") {
    s.kind = SimScript::Kind::demo;
  } else if (!named("poke:", SimScript::Kind::poke) && !named("grasp:", SimScript::Kind::grasp) &&
             !named("demo:", SimScript::Kind::demo)) {
    throw InputError("--script",
                     fmt::format("unknown script '{}' (explore, poke:NAME, grasp:NAME, demo or demo:NAME)", text));
  }
  return s;
}

namespace {

// An unknown object name is bad input: an InputError listing the scene's objects.
void check_script_object(const sim::Scene& scene, const SimScript& script) {
  if (script.object.empty()) return;
  std::string names;
  for (const auto& o : scene.objects) {
    if (o.name == script.object) return;
    if (!names.empty()) names.append(", ");
    names.append(o.name);
  }
  throw InputError("--script", fmt::format("no object '{}' in {} (objects: {})", script.object, scene.source, names));
}

}  // namespace

struct SimSession::Impl {
  Impl(engine::Context& context, const sim::Scene& scene_in, const SimScript& script, std::optional<int> forced,
       bool hide_robot)
      : scene(scene_in),
        robot(scene),
        renderer(context, scene, robot.model(), {.draw_robot = !hide_robot}),
        commands(robot, scene),
        forced_frames(forced) {
    // A named object is planned for where the physics has it when its plan starts, among the
    // world's true objects; in a demo a plan that fails is skipped, in a single-plan script it
    // ends the run.
    const auto named_plan = [&](const std::string& object, bool grasp, bool demo) {
      commands.plan((grasp ? "grasp " : "poke ") + object,
                    [this, object] {
                      const sim::Scene now = current_scene();
                      return CommandQueue::PlanTarget{
                          planning::planning_scene_from(now, object),
                          planning::estimate_from_object(now.objects[*robot.world().find_object(object)])};
                    },
                    {.allow_grasp = grasp, .failure_is_result = demo});
    };
    switch (script.kind) {
      case SimScript::Kind::explore: explore_frames = forced.value_or(kSimExploreFrames); break;
      case SimScript::Kind::poke:
      case SimScript::Kind::grasp:
        check_script_object(scene, script);
        named_plan(script.object, script.kind == SimScript::Kind::grasp, false);
        break;
      case SimScript::Kind::demo:
        check_script_object(scene, script);
        explore_frames = script.explore_frames;
        commands.head(0);
        for (const auto& o : scene.objects) {
          if (script.object.empty() || o.name == script.object) named_plan(o.name, false, true);
        }
        break;
    }
    see();
  }

  // The scene with every object where the physics has it now (for planning).
  sim::Scene current_scene() const {
    sim::Scene s = scene;
    for (std::size_t i = 0; i < s.objects.size(); ++i) s.objects[i].T_world_object = robot.world().object_pose(i);
    return s;
  }

  // Explores first - frames [0, explore_frames): the head pans between -A and A, turning where
  // it stops - then runs the queue.
  void drive() {
    if (frame_index < explore_frames) {
      if (!robot.poll().running()) {
        explore_target = -explore_target;
        const auto r = robot.head_pan(explore_target);
        if (!r.ok()) throw std::runtime_error(fmt::format("explore: head pan refused: {}", r.detail));
      }
      return;
    }
    if (explore_frames > 0 && !explored) {
      explored = true;
      if (robot.poll().running()) robot.stop();
      explore_log.push_back({{"frame", frame_index}, {"time", robot.time()}, {"command", "explore"}, {"result", "done"}});
    }
    commands.drive(frame_index);
  }

  void record_state() {
    const auto poses = robot.world().object_poses();
    for (std::size_t i = 0; i < poses.size(); ++i) object_poses[i].push_back(pose_json(poses[i]));
    const hardware::JointState js = robot.joint_state();
    nlohmann::json j = state_json(js.position);
    j["frame"] = frame_index;
    j["time"] = js.time;
    j["velocity"] = state_json(js.velocity);
    joint_frames.push_back(std::move(j));
  }

  bool idle() { return (explore_frames == 0 || explored) && commands.idle(); }

  // The world as a frame shows it, and the frame.
  struct Rendered {
    SimState state;
    SimFrame frame;
  };
  Rendered render_now() {
    const auto r0 = std::chrono::steady_clock::now();
    Rendered r;
    r.state.object_poses = robot.world().object_poses();
    r.state.robot = robot.world().robot_positions();
    r.state.frame_index = static_cast<std::uint32_t>(frame_index);
    r.frame = renderer.render(r.state);
    render_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - r0).count();
    return r;
  }

  // What the session's accessors report (SimSession::idle() and the rest): the world as the
  // frame in the sink shows it while the sink runs, and as the step left it between steps.
  // The next frame is simulated meanwhile, so the live state is the next frame's.
  struct Seen {
    bool idle = false;
    std::optional<std::string> last_plan_failure, last_execution_failure, dropped;
    std::optional<Side> holding;
    double render_ms_per_frame = 0;
  };
  void see() {
    seen.idle = idle();
    seen.last_plan_failure = commands.last_plan_failure();
    seen.last_execution_failure = commands.last_execution_failure();
    seen.dropped = commands.dropped();
    seen.holding = commands.holding();
    seen.render_ms_per_frame = render_ms / std::max(frame_index, 1);
  }

  // Drives the script and advances the physics by one frame; then, if the session goes on,
  // renders the frame after. Returns whether it goes on.
  bool advance() {
    const auto p0 = std::chrono::steady_clock::now();
    drive();
    robot.advance(sim_frame_seconds(scene));
    commands.check_finished(frame_index);
    physics_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - p0).count();
    ++frame_index;
    bool more = false;
    if (forced_frames) {
      more = frame_index < *forced_frames;
    } else {
      settle = idle() ? settle + 1 : 0;
      more = settle < kSettleFrames && frame_index < kMaxFrames;
    }
    if (more) next = render_now();
    return more;
  }

  // Two frames in flight: while the sink works on frame t (the pipeline's GPU and host work),
  // a thread drives the robot, steps the physics and renders frame t + 1, which neither depends
  // on the sink nor changes what it reads (the frame, its state, and `seen`). A command queued
  // between two steps (manipulate, look) is driven at the second one's advance, as before; a
  // frame rendered ahead shows the world as that advance left it, which no command changes.
  bool step(const std::function<void(const SimRecord&)>& sink) {
    if (object_poses.empty()) object_poses.resize(scene.objects.size());
    if (!next) next = render_now();  // the first frame, or one after the session said it ended
    const Rendered current = std::move(*next);
    next.reset();
    record_state();
    const int index = frame_index;
    const double time = robot.time();
    frame_times.push_back(time);
    see();
    // std::async's future waits for the thread in its destructor: if the sink throws, the
    // advance still finishes before the exception leaves (and what it threw is dropped).
    auto ahead = std::async(std::launch::async, [this] { return advance(); });
    sink(SimRecord{index, time, &current.frame, &current.state.robot, &current.state.object_poses});
    const bool more = ahead.get();
    see();
    return more;
  }

  sim::Scene scene;
  hardware::SimRobot robot;
  SceneRenderer renderer;
  CommandQueue commands;
  std::optional<int> forced_frames;
  int explore_frames = 0;  // the script's exploration comes first, over these frames
  bool explored = false;   // its end was handled (the head stopped, logged)
  double explore_target = -kExploreAmplitude;  // the first turn goes to +A
  std::vector<nlohmann::json> explore_log;
  int frame_index = 0;
  int settle = 0;
  double render_ms = 0, physics_ms = 0;
  std::vector<double> frame_times;
  std::vector<std::vector<nlohmann::json>> object_poses;
  std::vector<nlohmann::json> joint_frames;
  Seen seen;
  std::optional<Rendered> next;  // the frame the last advance rendered, for the next step
};

SimSession::SimSession(engine::Context& context, const sim::Scene& scene, const SimScript& script,
                       std::optional<int> frames, bool hide_robot)
    : impl_(std::make_unique<Impl>(context, scene, script, frames, hide_robot)) {}
SimSession::~SimSession() = default;

bool SimSession::step(const std::function<void(const SimRecord&)>& sink) { return impl_->step(sink); }
const sim::Scene& SimSession::scene() const { return impl_->scene; }
const Intrinsics& SimSession::intrinsics() const { return impl_->renderer.intrinsics(); }
const robot::RobotModel& SimSession::robot_model() const { return impl_->robot.model(); }

void SimSession::manipulate(const planning::ObjectEstimate& target, std::vector<planning::ObjectEstimate> obstacles,
                            Manipulation kind, const planning::GraspRequest& grasp) {
  const bool grasping = kind == Manipulation::grasp;
  impl_->commands.plan_perceived(target, std::move(obstacles), {.allow_grasp = grasping, .grasp_only = grasping, .grasp = grasp});
  impl_->settle = 0;
  impl_->see();  // not idle now
}

void SimSession::look(double head_pan) {
  impl_->commands.head(head_pan);
  impl_->settle = 0;
  impl_->see();
}

bool SimSession::idle() const { return impl_->seen.idle; }

const std::optional<std::string>& SimSession::last_plan_failure() const { return impl_->seen.last_plan_failure; }
const std::optional<std::string>& SimSession::last_execution_failure() const {
  return impl_->seen.last_execution_failure;
}
const std::optional<std::string>& SimSession::dropped() const { return impl_->seen.dropped; }
std::optional<robot::Side> SimSession::holding() const { return impl_->seen.holding; }
std::string SimSession::frame_source_note() const {
  return fmt::format("render {:.0f} ms", impl_->seen.render_ms_per_frame);
}
double SimSession::render_ms() const { return impl_->render_ms; }
double SimSession::physics_ms() const { return impl_->physics_ms; }

std::string SimSession::objects_json() const {
  nlohmann::json out;
  out["scene"] = impl_->scene.source;
  out["frame_seconds"] = sim_frame_seconds(impl_->scene);
  out["pose_format"] = "T_world_object per frame: x y z (m), qw qx qy qz";
  out["frame_times"] = impl_->frame_times;
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < impl_->scene.objects.size(); ++i) {
    const sim::SceneObject& o = impl_->scene.objects[i];
    nlohmann::json j;
    j["name"] = o.name;
    j["id"] = object_mask_id(i);
    // Bounding box in the object's frame.
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    nlohmann::json parts = nlohmann::json::array();
    for (const sim::Part& p : o.parts) {
      for (int axis = 0; axis < 3; ++axis) {
        const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
        hi[axis] = std::max(hi[axis], sim::support_point(p.shape, p.T_object_part, e)[axis]);
        lo[axis] = std::min(lo[axis], sim::support_point(p.shape, p.T_object_part, -e)[axis]);
      }
      parts.push_back({{"shape", shape_name(p.shape.kind)},
                       {"size", shape_size(p.shape)},
                       {"colour", rgb(p.appearance.color)},
                       {"pose_in_object", pose_json(p.T_object_part)}});
    }
    j["shape"] = o.parts.size() == 1 ? shape_name(o.parts.front().shape.kind) : "compound";
    const Eigen::Vector3d size = hi - lo;
    j["size"] = {size.x(), size.y(), size.z()};  // bounding box edge lengths, object frame (m)
    j["colour"] = rgb(o.parts.front().appearance.color);
    j["mass"] = o.mass;
    j["parts"] = parts;
    j["poses"] = impl_->object_poses.empty() ? nlohmann::json::array() : nlohmann::json(impl_->object_poses[i]);
    objects.push_back(std::move(j));
  }
  out["objects"] = std::move(objects);
  // Decals are flat (no body, fixed to the table top) but have their own mask ids: appearance
  // alone cannot tell the paper sheet from an object.
  nlohmann::json decals = nlohmann::json::array();
  for (std::size_t i = 0; i < impl_->scene.decals.size(); ++i) {
    const sim::Decal& d = impl_->scene.decals[i];
    decals.push_back({{"name", d.name},
                      {"id", decal_mask_id(i)},
                      {"size", {d.size.x(), d.size.y()}},
                      {"colour", rgb(d.appearance.color)},
                      {"pose", pose_json(d.T_world_decal)}});
  }
  out["decals"] = std::move(decals);
  return out.dump(1) + "\n";
}

std::string SimSession::robot_json() const {
  const robot::RobotModel& m = impl_->robot.model();
  nlohmann::json out;
  out["frame_seconds"] = sim_frame_seconds(impl_->scene);
  out["joints"] = {{"left", m.arm(Side::left).joint_names},
                   {"right", m.arm(Side::right).joint_names},
                   {"head_pan", "head_pan"},
                   {"gripper", "finger joint position per side [left, right] (m, 0 = closed)"}};
  out["frames"] = impl_->joint_frames;
  // The exploration's end, then the queue's commands, in the order they happened.
  std::vector<nlohmann::json> log = impl_->explore_log;
  log.insert(log.end(), impl_->commands.log().begin(), impl_->commands.log().end());
  std::stable_sort(log.begin(), log.end(),
                   [](const nlohmann::json& a, const nlohmann::json& b) { return a["frame"] < b["frame"]; });
  out["commands"] = std::move(log);
  return out.dump(1) + "\n";
}

namespace {

std::string matrix_text(const Eigen::Matrix4d& m) {
  std::string s;
  for (int r = 0; r < 4; ++r) {
    s += fmt::format("{:.9g} {:.9g} {:.9g} {:.9g}\n", m(r, 0), m(r, 1), m(r, 2), m(r, 3));
  }
  return s;
}

void write_frame(const std::filesystem::path& out, const SimRecord& r) {
  const SimFrame& f = *r.frame;
  const std::string stem = fmt::format("frame-{:06d}", r.index);
  cv::Mat rgba(f.rgba.height, f.rgba.width, CV_8UC4, const_cast<std::uint32_t*>(f.rgba.pixels.data()));
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  io::write_image_atomic(out / (stem + ".color.png"), bgr);
  cv::Mat depth(f.depth_mm.height, f.depth_mm.width, CV_16UC1, const_cast<std::uint16_t*>(f.depth_mm.pixels.data()));
  io::write_image_atomic(out / (stem + ".depth.png"), depth);
  cv::Mat mask(f.mask.height, f.mask.width, CV_16UC1);
  for (int y = 0; y < f.mask.height; ++y) {
    for (int x = 0; x < f.mask.width; ++x) {
      mask.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(std::min<std::uint32_t>(f.mask.at(x, y), 65535u));
    }
  }
  io::write_image_atomic(out / (stem + ".mask.png"), mask);
  io::write_text_atomic(out / (stem + ".pose.txt"), matrix_text(f.T_world_camera.matrix()));
}

#if SLAMM_WITH_ROS
// ROS time starts at 0 but a bag takes no message stamped 0: the bag's clock is simulated time
// from 1 s.
constexpr double kBagEpoch = 1.0;

void write_bag_frame(ros1::RgbdBagWriter& bag, const robot::RobotModel& model, const SimRecord& r) {
  const ros1::RgbdFrameView view = rgbd_view(*r.frame, kBagEpoch + r.time);
  bag.write_frame(view);
  bag.write_joint_state(model, hardware::JointState{*r.joints, {}, r.time}, view.stamp);
}
#endif

}  // namespace

void run_sim(const SimOptions& o) {
  SimScript script = parse_sim_script(o.script);
  if (o.frames && *o.frames < 1) throw InputError("--frames", "must be at least 1");
  if (o.explore_frames) {
    if (script.kind != SimScript::Kind::demo) throw InputError("--explore-frames", "goes with --script demo or demo:NAME");
    if (*o.explore_frames < 1) throw InputError("--explore-frames", "must be at least 1");
    script.explore_frames = *o.explore_frames;
  }
  if (o.out.empty() && !o.out_bag) throw InputError("--out", "is required (or --out-bag FILE, or --ros)");
  const sim::Scene scene = o.scene ? sim::load_scene(*o.scene) : sim::default_scene();
  check_script_object(scene, script);
  const bool folder = !o.out.empty();
  if (folder) {
    std::error_code ec;
    std::filesystem::create_directories(o.out, ec);
    if (ec || !std::filesystem::is_directory(o.out)) throw InputError(o.out, "cannot create the output folder");
  }
#if SLAMM_WITH_ROS
  std::unique_ptr<ros1::RgbdBagWriter> bag;
  if (o.out_bag) {
    try {
      bag = std::make_unique<ros1::RgbdBagWriter>(*o.out_bag);
    } catch (const ros1::RgbdBagError& e) {
      throw InputError(*o.out_bag, e.problem());
    }
  }
#else
  if (o.out_bag) throw InputError("--out-bag", "this slamm was built without ROS (-DSLAMM_WITH_ROS=OFF)");
#endif

  engine::Context context;
  SimSession session(context, scene, script, o.frames, o.hide_robot);
  const Intrinsics& k = session.intrinsics();
  if (folder) {
    io::write_text_atomic(o.out / "camera-intrinsics.txt",
                          fmt::format("{:.9g} 0 {:.9g}\n0 {:.9g} {:.9g}\n0 0 1\n", k.fx, k.cx, k.fy, k.cy));
    // Frame folders without it are read at 7-Scenes' 30 Hz (host/io/frame_folder.h).
    io::write_text_atomic(o.out / io::kFrameRateFile, fmt::format("{:.9g}\n", scene.camera.fps));
  }
  const bool tty = isatty(fileno(stdout)) != 0;
  const auto start = std::chrono::steady_clock::now();
  int frames = 0;
  bool more = true;
  while (more) {
    more = session.step([&](const SimRecord& r) {
      if (folder) write_frame(o.out, r);
#if SLAMM_WITH_ROS
      if (bag) write_bag_frame(*bag, session.robot_model(), r);
#endif
    });
    ++frames;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (tty || frames % 20 == 0 || !more) {
      std::fprintf(stdout, "%sframe %d  %.1f fps%s", tty ? "\r" : "", frames, frames / elapsed, tty ? "\033[K" : "\n");
      std::fflush(stdout);
    }
  }
  if (tty) std::fprintf(stdout, "\n");
  if (folder) {
    io::write_text_atomic(o.out / "objects.json", session.objects_json());
    io::write_text_atomic(o.out / "robot.json", session.robot_json());
  }
#if SLAMM_WITH_ROS
  if (bag) bag->close();
#endif
  std::string wrote = folder ? o.out.string() : "";
  if (o.out_bag) wrote += (wrote.empty() ? "" : " and ") + o.out_bag->string();
  fmt::print("{} frames ({:.1f} s simulated); wrote {}\n", frames, frames * sim_frame_seconds(scene), wrote);
}

}  // namespace slamm
