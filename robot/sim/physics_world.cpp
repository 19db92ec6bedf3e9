#include "robot/sim/physics_world.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "robot/kinematics/forward_kinematics.h"

namespace slamm::sim {
namespace {

constexpr const char* kModelFile = "slamm_scene.xml";

// MuJoCo reads models from files only; its virtual file system makes the in-memory XML one.
// mjVFS holds 2000 file slots (about 2 MB), so it lives on the heap.
mjModel* load_from_memory(const std::string& xml) {
  struct VfsDeleter {
    void operator()(mjVFS* v) const {
      mj_deleteVFS(v);
      delete v;
    }
  };
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kModelFile, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("MuJoCo: cannot create the in-memory model file");
  }
  std::memcpy(vfs->filedata[vfs->nfile - 1], xml.data(), xml.size());
  std::array<char, 1024> error{};
  mjModel* model = mj_loadXML(kModelFile, vfs.get(), error.data(), static_cast<int>(error.size()));
  if (model == nullptr) {
    std::string what(error.data());
    std::replace(what.begin(), what.end(), '\n', ' ');
    throw std::runtime_error("MuJoCo rejected the generated scene model: " + what);
  }
  return model;
}

int require_id(const mjModel* m, int type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("MuJoCo model lacks '" + name + "'");
  return id;
}

}  // namespace

PhysicsWorld::PhysicsWorld(const Scene& scene, robot::RobotModel robot,
                           const PhysicsOptions& options)
    : options_(options),
      robot_(std::move(robot)),
      T_world_base_(scene.T_world_torso),
      mjcf_(scene_to_mjcf(scene, robot_, options)),
      model_(load_from_memory(mjcf_)),
      data_(mj_makeData(model_.get())),
      joints_(*model_, robot_) {
  if (!data_) throw std::runtime_error("MuJoCo: cannot allocate the simulation state");
  for (const SceneObject& o : scene.objects) {
    const int joint = require_id(model_.get(), mjOBJ_JOINT, object_body_name(o.name));
    objects_.push_back({o.name, model_->jnt_qposadr[joint]});
  }
  place_robot(neutral_robot_state(robot_));
}

PhysicsWorld::PhysicsWorld(const Scene& scene, const PhysicsOptions& options)
    : PhysicsWorld(scene, robot::baxter_model(), options) {}

void PhysicsWorld::step(int steps) {
  for (int i = 0; i < steps; ++i) {
    // Split step: the feed-forward torques need this state's bias forces (computed in step1)
    // and must be in place before the accelerations (step2).
    mj_step1(model_.get(), data_.get());
    joints_.apply_feedforward(*model_, targets_, *data_);
    mj_step2(model_.get(), data_.get());
    // MuJoCo answers a non-finite state by resetting to the initial one with a warning; a
    // world that jumps back in time must stop the run instead.
    for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) {
      if (data_->warning[w].number > 0) {
        throw std::runtime_error(
            fmt::format("physics diverged at t = {:.3f} s (non-finite state)", data_->time));
      }
    }
  }
}

std::optional<std::size_t> PhysicsWorld::find_object(std::string_view name) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].name == name) return i;
  }
  return std::nullopt;
}

Pose PhysicsWorld::object_pose(std::size_t i) const {
  // Read qpos, not xpos/xquat: after mj_step those still describe the state before the step.
  const mjtNum* q = data_->qpos + objects_.at(i).qpos_address;
  Pose T = Pose::Identity();
  T.translation() = Eigen::Vector3d(q[0], q[1], q[2]);
  T.linear() = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  return T;
}

std::vector<Pose> PhysicsWorld::object_poses() const {
  std::vector<Pose> poses;
  poses.reserve(objects_.size());
  for (std::size_t i = 0; i < objects_.size(); ++i) poses.push_back(object_pose(i));
  return poses;
}

void PhysicsWorld::set_robot_targets(const RobotTargets& targets) {
  targets_ = targets;
  joints_.set_position_targets(targets_.position, *data_);
}

void PhysicsWorld::place_robot(const robot::RobotState& q) {
  joints_.set_positions(q, *data_);
  set_robot_targets({q, robot::RobotState{}, robot::RobotState{}});
  mj_forward(model_.get(), data_.get());
}

std::vector<Pose> PhysicsWorld::robot_link_poses() const {
  std::vector<Pose> poses = robot::link_poses(robot_, robot_positions());
  for (Pose& T : poses) T = T_world_base_ * T;
  return poses;
}

WorldState PhysicsWorld::state() const {
  WorldState s;
  s.time = time();
  for (std::size_t i = 0; i < objects_.size(); ++i)
    s.objects.push_back({objects_[i].name, object_pose(i)});
  s.joints = robot_positions();
  s.T_world_base = T_world_base_;
  s.T_world_links = robot_link_poses();
  return s;
}

}  // namespace slamm::sim
