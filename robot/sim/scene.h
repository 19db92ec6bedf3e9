// The simulated table-top world as data: what assets/scenes/*.json describe, after parsing and
// validation (scene_parser.h). Everything here is in SI units (metres, kilograms) and in the
// world frame unless named otherwise: z up, the floor at z = 0.
//
// Pose naming follows host/core/pose.h: T_a_b maps points from frame b into frame a; the type is
// the same (Eigen::Isometry3d), so host uses these poses without conversion.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "robot/kinematics/robot_model.h"

namespace slamm::sim {

using Pose = Eigen::Isometry3d;
using Rgb = Eigen::Vector3f;  // sRGB, each channel in [0, 1]

// A texture computed from a formula, so that scenes stay text and renderers need no image files.
// Coordinates are metres on the surface (the decal's or table's plane, or an object's local
// frame), so a pattern keeps its physical scale whatever the shape's size.
struct ProceduralTexture {
  enum class Kind { kChecker, kStripes, kNoise };
  Kind kind = Kind::kChecker;
  std::array<Rgb, 2> colors{};  // checker squares / stripe bands / noise blend end points
  double scale = 0;             // checker cell edge, stripe period, or noise feature size (m)
  double angle_deg = 0;         // rotation of the pattern in its plane (stripes, checker)
};

struct Appearance {
  // Plain colour; for a texture, the mean of its two colours (what flat shading and MuJoCo's
  // viewer show).
  Rgb color = Rgb::Constant(0.5f);
  std::optional<ProceduralTexture> texture;
};

enum class ShapeKind { kBox, kCylinder, kSphere, kCapsule };

// One convex primitive in its own frame, centred on the origin; cylinders and capsules run
// along the local z axis.
struct Shape {
  ShapeKind kind = ShapeKind::kBox;
  Eigen::Vector3d extents = Eigen::Vector3d::Zero();  // box: full edge lengths x, y, z
  double radius = 0;                                  // cylinder, sphere, capsule
  double length = 0;  // cylinder: height; capsule: end-to-end length including both caps
};

// A primitive placed in its object's frame: a primitive object has one part at the identity,
// a compound object several (they may overlap: one rigid body, no contacts between its parts).
struct Part {
  Shape shape;
  Pose T_object_part = Pose::Identity();
  Appearance appearance;
};

// A movable rigid object: one free body in the physics world.
struct SceneObject {
  std::string name;
  std::vector<Part> parts;
  // Initial pose. The file gives x, y and the orientation; z is computed so that the object's
  // lowest point touches the table top (objects start resting, never dropped or sunk).
  Pose T_world_object = Pose::Identity();
  double mass = 0;      // kg, shared among the parts in proportion to their volume
  double friction = 0;  // sliding (Coulomb) coefficient
};

// The static table. Its frame: origin at the centre of the top surface, z up, x along `size.x`.
struct Table {
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // top surface, x and y (m)
  double height = 0;                               // top surface above the floor (m)
  double thickness = 0;                            // of the top slab (m)
  Pose T_world_table = Pose::Identity();           // yaw only: tables stand level
  Appearance appearance;
  double friction = 0;
};

// A flat pattern that is part of the table (the paper's white sheet "considered part of the
// desk"): texture only, no geometry, never moves, never in the physics world.
struct Decal {
  std::string name;
  Eigen::Vector2d size = Eigen::Vector2d::Zero();  // x, y in the decal's frame (m)
  Pose T_world_decal = Pose::Identity();           // on the table top, z up
  Appearance appearance;
};

// Depth-sensor noise, each effect switchable so that tests can isolate one. Applied by the
// renderer (host) to the ideal depth; parameters default to Kinect-like values.
struct DepthNoise {
  // Structured-light depth comes in disparity steps, so the depth step grows with z^2:
  // step(z) = step_at_1m * z^2.
  struct Quantization {
    bool enabled = false;
    double step_at_1m = 0;
  };
  // Axial Gaussian noise sigma(z) = sigma_min + sigma_z2 * (z - z_min)^2 (Nguyen, Izadi and
  // Lovell, "Modeling Kinect sensor noise", 2012: 0.0012 + 0.0019 (z - 0.4)^2).
  struct AxialNoise {
    bool enabled = false;
    double sigma_min = 0;
    double sigma_z2 = 0;
    double z_min = 0;
  };
  // Surfaces seen at a grazing angle return nothing: the drop probability ramps linearly from 0
  // at start_deg to 1 at end_deg (angle between the surface normal and the viewing ray).
  struct GrazingDropout {
    bool enabled = false;
    double start_deg = 0;
    double end_deg = 0;
  };
  // Pixels next to a depth discontinuity (a jump above depth_jump) drop out with `probability`
  // within width_px of it: the "flying pixel" shadow of real sensors.
  struct EdgeDropout {
    bool enabled = false;
    double depth_jump = 0;
    int width_px = 0;
    double probability = 0;
  };
  Quantization quantization;
  AxialNoise axial;
  GrazingDropout grazing;
  EdgeDropout edges;
};

// The head-mounted RGB-D camera (pinhole, OpenCV convention: x right, y down, z forward).
struct Camera {
  int width = 640;
  int height = 480;
  double fps = 20;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels
  double min_depth = 0, max_depth = 0;    // valid range (m); outside it depth reads 0
  // Where it is mounted is the robot's: the description's head.rgbd_optical (see
  // camera_pose_in_world).
  DepthNoise noise;
};

struct Light {
  enum class Kind { kAmbient, kDirectional, kPoint };
  Kind kind = Kind::kAmbient;
  Rgb color = Rgb::Ones();                                // linear intensity per channel
  Eigen::Vector3d direction = -Eigen::Vector3d::UnitZ();  // directional: travel direction
  Eigen::Vector3d position = Eigen::Vector3d::Zero();     // point
};

struct Scene {
  std::string source;  // file name the scene came from, for messages
  Table table;
  std::vector<SceneObject> objects;
  std::vector<Decal> decals;
  Pose T_world_torso = Pose::Identity();  // Baxter's base/torso frame
  Camera camera;
  std::vector<Light> lights;
  std::uint64_t seed = 0;  // every random choice of the simulation (camera noise, textures)
};

// T_world_camera of the head camera (OpenCV axes) at head pan `pan`: the robot's RGB-D sensor
// (robot::head_rgbd_pose) with the robot placed as the scene places it.
Pose camera_pose_in_world(const Scene& scene, const robot::HeadModel& head, double pan = 0);

}  // namespace slamm::sim
