// Readers for the value types that recur in a scene file (colours, textures, poses, shapes,
// the camera, lights). Internal to the scene parser; each throws SceneError naming the key.
#pragma once

#include "robot/sim/json_reader.h"
#include "robot/sim/scene.h"

namespace slamm::sim {

// "color": [r, g, b] in [0, 1] or "#rrggbb".
Rgb parse_color(const JsonNode& node);

// Exactly one of "color" / "texture" from `obj` (which must allow both keys).
Appearance parse_appearance(const JsonObject& obj);

// Exactly one of "yaw_deg" (about +z) / "quaternion" ([w, x, y, z], unit) from a pose object.
Eigen::Quaterniond parse_orientation(const JsonObject& pose);

// {"position": [x, y, z], "yaw_deg" | "quaternion"}.
Pose parse_spatial_pose(const JsonNode& node);

// "shape" (box, cylinder, sphere, capsule) and its "size" from `obj` (see shape_size_help).
Shape parse_shape(const JsonObject& obj);

Camera parse_camera(const JsonNode& node);
Light parse_light(const JsonNode& node);

}  // namespace slamm::sim
