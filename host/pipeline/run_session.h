// What `slamm run` drives (run_job.h): a robot with a head camera, one camera frame at a time.
// In-process it is the simulated world (SimSession, sim_job.h); with --ros a Baxter and an RGB-D
// camera on the ROS graph (RosSession, ros_session.h), the simulated one behind `slamm sim --ros`
// or the real one. The loop reads frames and joints, and queues manipulations; it never knows
// which is behind.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "host/core/intrinsics.h"
#include "host/core/pose.h"
#include "host/sim/scene_renderer.h"
#include "robot/kinematics/robot_model.h"
#include "robot/planning/manipulation_planner.h"
#include "robot/planning/planning_scene.h"
#include "robot/sim/scene.h"

namespace slamm {

// One camera frame as a session hands it to its sink. From a real camera, `frame` holds the
// depth (mm, and metres in `depth`), colour, intrinsics and T_world_camera (the head's
// kinematics at the frame's stamp) and nothing else; `object_poses` is null.
struct SimRecord {
  int index = 0;
  double time = 0;  // seconds on the session's clock
  const SimFrame* frame = nullptr;
  const robot::RobotState* joints = nullptr;  // the state the frame shows
  // Every object's true pose then (the scene's order): the simulator's ground truth, for
  // evaluating what was learned, never for the pipeline to read. Null without a simulator.
  const std::vector<sim::Pose>* object_poses = nullptr;
};

// The robot or the camera is gone (a backend failure, no frames): the run cannot go on, but
// what it learned so far stands.
struct SessionLost : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class RunSession {
 public:
  virtual ~RunSession() = default;

  virtual const Intrinsics& intrinsics() const = 0;
  virtual const robot::RobotModel& robot_model() const = 0;
  // The world's layout as the run knows it: where the robot stands and the table (and, from a
  // simulator, the objects' truth for evaluation).
  virtual const sim::Scene& scene() const = 0;

  // Hands the next frame to `sink`, then lets the robot go on by one frame. Returns false after
  // a fixed-length session's last frame. Throws SessionLost when the robot or the camera is gone.
  virtual bool step(const std::function<void(const SimRecord&)>& sink) = 0;

  // Queues a manipulation of a perceived object: planned when it starts, from the robot's state
  // then, among the table and `obstacles` (the other perceived objects). If planning fails the
  // session goes on idle and last_plan_failure() says why.
  enum class Manipulation {
    poke,
    grasp,  // grasp, lift and turn the object in front of the head camera; no grasp fits: a failure
  };
  // `grasp`: what a grasp does besides (put the object back, close across an earlier grasp).
  virtual void manipulate(const planning::ObjectEstimate& target, std::vector<planning::ObjectEstimate> obstacles,
                          Manipulation kind, const planning::GraspRequest& grasp) = 0;
  // Queues turning the head to a pan angle (radians).
  virtual void look(double head_pan) = 0;
  // Nothing queued, running or exploring.
  virtual bool idle() const = 0;
  // Why the latest plan failed; empty after one that succeeded.
  virtual const std::optional<std::string>& last_plan_failure() const = 0;
  // How the latest manipulation's execution ended early (a command refused, or failed on the
  // robot: an arm that fell behind its trajectory); empty while it runs and after it succeeded.
  virtual const std::optional<std::string>& last_execution_failure() const = 0;
  // How the latest grasp lost its object - the fingers closed on nothing, or it slipped out
  // while carried; the arm then stopped and released. Empty while it holds, and after a poke.
  virtual const std::optional<std::string>& dropped() const = 0;
  // The arm that carries the grasped object now (lifting, carrying or turning it); nullopt
  // when none does.
  virtual std::optional<robot::Side> holding() const = 0;
  // For the progress line: what producing a frame costs (rendering, or waiting for the camera).
  virtual std::string frame_source_note() const = 0;

  // Tells the outside world how the run goes (a ROS session: /slamm/status and /tf); the
  // simulator in-process has no one to tell.
  // `json`: one object, at least {"state": ...}.
  virtual void report_status(const std::string& json) { (void)json; }
  // A learned object's pose, world frame, as it was last tracked.
  virtual void report_object(int id, const Pose& world_from_object) { (void)id, (void)world_from_object; }
};

}  // namespace slamm
