// `slamm sim`: runs the simulated world (robot/hardware SimRobot over MuJoCo, host/sim's GPU
// head camera) under a script and records a frame-folder data set (host/io/frame_folder.h):
//   camera-intrinsics.txt, frame-NNNNNN.{color,depth,pose}.txt/png as `slamm fuse` reads them,
//   frame-rate.txt          the camera's rate in Hz, so that readers time the frames right
//   frame-NNNNNN.mask.png   16-bit instance ids (host/sim/scene_renderer.h: 0 = background,
//                           1..N = objects in scene order, 500 + d = decal d, 1000 + l = robot
//                           link l)
//   objects.json            per object: name, mask id, shape, size, colour, world pose per frame;
//                           per decal (`decals`): name, mask id, size, colour, world pose
//   robot.json              joint names; positions (and velocities) per frame; commands run
// and/or, with --out-bag, the frames and joint states as a rosbag.
// The camera runs at the scene camera's fps (20 in the default scene): each frame the physics
// advances 1/fps (50 ms) while the robot executes its current command.
//
// Scripts: `explore` pans the head over the table; `poke:NAME` plans a poke of the object
// (robot/planning) and executes it; `grasp:NAME` a grasp with its view trajectory; `demo`
// explores, then pokes each object once (`demo:NAME`: only that one).
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/context.h"
#include "host/pipeline/run_session.h"
#include "host/sim/scene_renderer.h"
#include "robot/planning/planning_scene.h"
#include "robot/sim/scene.h"

namespace slamm {

// Simulated seconds between camera frames: 1 / the scene camera's fps.
inline double sim_frame_seconds(const sim::Scene& scene) { return 1.0 / scene.camera.fps; }
inline constexpr int kSimExploreFrames = 240;     // the paper's sequences: 200-300 frames

struct SimScript {
  enum class Kind { explore, poke, grasp, demo };
  Kind kind = Kind::explore;
  std::string object;  // poke / grasp; demo: the one object to poke (empty: all)
  int explore_frames = kSimExploreFrames;  // demo: frames of exploring before the pokes
};

// "explore", "poke:NAME", "grasp:NAME", "demo" or "demo:NAME"; throws InputError naming --script.
SimScript parse_sim_script(const std::string& text);

struct SimOptions {
  std::optional<std::filesystem::path> scene;  // default: the embedded default scene
  std::filesystem::path out;                   // the frame folder (may be empty with out_bag)
  // A rosbag of the same frames (robot/ros/rgbd_bag.h: rgb8, 16UC1 mm, CameraInfo on the openni
  // topics, /robot/joint_states), stamped 1 s + simulated time. Builds with ROS only.
  std::optional<std::filesystem::path> out_bag;
  std::optional<int> frames;  // default: explore 240, a plan until it ends and settles
  std::string script = "explore";
  std::optional<int> explore_frames;  // demo: frames of exploring before the pokes (default 240)
  bool hide_robot = false;  // the camera does not see the robot (SimSession)
};

// Runs the job; prints a progress line; throws InputError / SceneError / std::runtime_error
// with one-line messages on bad input.
void run_sim(const SimOptions& options);

// The simulated world under a script, one camera frame at a time (for run_sim and the bench).
class SimSession final : public RunSession {
 public:
  // Checks the script against the scene (unknown object names throw InputError). With
  // `frames`, exactly that many frames (explore pans for all of them); without, the script
  // runs to its end (explore: 240 frames; plans: until executed) plus 1 s of settling.
  // `hide_robot`: the camera does not see the robot (it still acts): a sequence in which things
  // move with no robot in view, for `slamm run --dataset`'s tests.
  SimSession(engine::Context& context, const sim::Scene& scene, const SimScript& script,
             std::optional<int> frames = std::nullopt, bool hide_robot = false);
  ~SimSession() override;
  SimSession(const SimSession&) = delete;
  SimSession& operator=(const SimSession&) = delete;

  // Hands the current state's frame (`index`) to `sink` while a thread drives the script,
  // advances the physics by one frame and renders the next one. Returns false after the last
  // frame. While the sink runs, idle(), dropped() and the rest say what they said when the
  // frame was taken; between steps, what the step left.
  bool step(const std::function<void(const SimRecord&)>& sink) override;

  const sim::Scene& scene() const override;
  const Intrinsics& intrinsics() const override;
  const robot::RobotModel& robot_model() const override;

  // RunSession: the manipulations are planned among the table and the given obstacles, not the
  // world's truth.
  void manipulate(const planning::ObjectEstimate& target, std::vector<planning::ObjectEstimate> obstacles,
                  Manipulation kind, const planning::GraspRequest& grasp) override;
  void look(double head_pan) override;
  bool idle() const override;
  const std::optional<std::string>& last_plan_failure() const override;
  const std::optional<std::string>& last_execution_failure() const override;
  const std::optional<std::string>& dropped() const override;
  std::optional<robot::Side> holding() const override;
  std::string frame_source_note() const override;
  // JSON text of objects.json / robot.json for the frames stepped so far.
  std::string objects_json() const;
  std::string robot_json() const;
  double render_ms() const;   // wall time spent rendering (incl. read-back), all frames
  double physics_ms() const;  // wall time spent in physics and planning, all frames

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slamm
