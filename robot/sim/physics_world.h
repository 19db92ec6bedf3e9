// The simulated table-top world: MuJoCo physics built from a Scene. One fixed timestep; the same
// scene and the same sequence of probe commands give bit-identical trajectories (MuJoCo is
// deterministic and nothing here draws random numbers - the scene's seed is for the camera).
//
// Until Baxter's arms join the model, the only actuator is the poke probe (mjcf_writer.h): a
// kinematic stand-in for the fingertip. Move-only; one world per scene instance.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "robot/sim/mjcf_writer.h"
#include "robot/sim/scene.h"

namespace slamm::sim {

class PhysicsWorld {
 public:
  // Throws std::runtime_error when MuJoCo rejects the generated model (a bug, not bad input:
  // scenes are validated when parsed).
  explicit PhysicsWorld(const Scene& scene, const PhysicsOptions& options = {});

  // Advances by `steps` fixed timesteps. Throws std::runtime_error if the simulation diverges
  // (MuJoCo flags a non-finite state) instead of silently resetting it as MuJoCo would.
  void step(int steps = 1);
  double time() const { return data_->time; }
  double timestep() const { return model_->opt.timestep; }

  // Objects, in the scene's order.
  std::size_t object_count() const { return objects_.size(); }
  const std::string& object_name(std::size_t i) const { return objects_.at(i).name; }
  std::optional<std::size_t> find_object(std::string_view name) const;
  Pose object_pose(std::size_t i) const;  // T_world_object now
  std::vector<Pose> object_poses() const;

  // The probe's fingertip (see ProbeOptions). Setting it teleports the probe: the next step sees
  // it there. Drive it in small increments (probe_motion.h) so contacts push rather than jump.
  void set_probe_position(const Eigen::Vector3d& fingertip);
  Eigen::Vector3d probe_position() const;
  void park_probe() { set_probe_position(options_.probe.park_position); }
  const PhysicsOptions& options() const { return options_; }

  // For tests and future backends (the arms): the underlying MuJoCo model and state.
  const mjModel& model() const { return *model_; }
  const mjData& data() const { return *data_; }
  const std::string& mjcf() const { return mjcf_; }

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const { mj_deleteData(d); }
  };
  struct ObjectSlot {
    std::string name;
    int qpos_address = 0;  // free joint: x y z, then quaternion w x y z
  };

  PhysicsOptions options_;
  std::string mjcf_;
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
  std::vector<ObjectSlot> objects_;
  int probe_mocap_ = -1;
};

}  // namespace slamm::sim
