// `slamm run`: the system of the paper end to end on the simulated robot (issue 6), as a state
// machine: explore (pan the head over the table; E tracks and F fuses every frame into S_0)
// -> discover (D on K of the exploration frames: candidates C') -> for each candidate,
// manipulate (plan a poke from the candidate's estimated box among the other candidates,
// execute it) and watch (Gamma on every frame: the live frame against S_0's virtual view, the
// robot's links left out) -> verify (a candidate whose footprint moved is an object, one that
// did not is rejected, one the robot cannot reach is reported) -> export.
//
// While a candidate is poked its 3D model learns (objects/object_learner.h): seeded from its
// discovery segment, tracked and fused on every watched frame; a verified candidate's model is
// exported.
//
// Writes
//   OUT/report.json         per verified object: its model's file, pose, extents, frames tracked
//                           and lost (with why), and against the simulator's truth its name and
//                           mean surface error; the rejected candidates with the reason; timings
//   OUT/objects/object_NN.glb, .ply  each verified object's model (object_export.h)
//   OUT/trajectory.txt      the camera's poses (TUM format)
//   OUT/scene.glb, .ply     S_0's mesh
//   OUT/candidates.json     D's candidates (as `slamm discover` writes them) and the support plane
//   OUT/verification.json   per candidate: what was done, the motion evidence, the verdict; with
//                           the simulator's ground truth (`truth`) for evaluation only
//   OUT/metrics.json        stage timings and counts
//   OUT/figures/            discovery overlays; per candidate the frame of its strongest motion
//                           (live frame, motion regions, Gamma's contours, its footprint); per
//                           object its last tracking mask and its model's Phong-shaded ray cast
// With `ros` the same loop runs on a Baxter and a camera on the ROS graph (ros_session.h).
// In simulation two frames are in flight: the next frame is simulated and rendered while the
// loop works on this one (SimSession::step). Not yet: the level set (G, L, H) as the objects'
// tracking mask, or the scene's work of one frame beside the objects' of the one before.
#pragma once

#include <filesystem>
#include <optional>

#include "robot/ros/rgbd_topics.h"

namespace slamm {

struct RunOptions {
  std::optional<std::filesystem::path> scene;  // default: the embedded table-top scene
  std::filesystem::path out;
  int explore_frames = 120;    // the head pans over the table for this many frames (20 per second)
  int discovery_frames = 10;   // K, spread evenly over the exploration
  int resolution = 256;        // S_0's voxels per side
  int settle_frames = 20;      // frames watched after a manipulation ends (the object comes to rest)
  int max_manipulation_frames = 600;  // a poke still running after this is stopped
  int max_grasp_frames = 1200;        // a grasp: the view trajectory alone is 500 frames
  // After the pokes, grasp the narrowest verified object the gripper takes and turn it in front
  // of the camera. Off by default: the learner loses the object when it is lifted and the hand
  // hides it through the view (see the closing note of session 7).
  bool grasp = false;
  // With grasp: put the object back after its views and grasp it again, the fingers across the
  // first grasp's (those hid the sides they held).
  bool regrasp = true;
  // The robot and camera over ROS (host/pipeline/ros_session.h) instead of the simulator
  // in-process; `scene` then only places the robot and the table (its objects are not read).
  bool ros = false;
  ros1::RgbdTopics topics;   // with ros: the camera's topics
  double watchdog_s = 0.5;   // with ros: joint states this old while the robot moves: it is gone
};

// Throws InputError / SceneError on bad input, std::runtime_error when a stage cannot go on;
// SessionLost (run_session.h) when the robot or the camera is gone mid-run, after writing the
// report of what was done until then (the models already exported stay).
void run_loop(const RunOptions& options);

}  // namespace slamm
