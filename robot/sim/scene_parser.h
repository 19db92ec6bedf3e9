// Scene files (assets/scenes/*.json, format in assets/scenes/README.md) to a validated Scene.
// Every problem - bad JSON, an unknown or missing key, a wrong type, a non-positive size,
// objects that interpenetrate or overhang the table - is a SceneError whose one-line message
// names the file and the key path.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "robot/sim/scene.h"

namespace slamm::sim {

// `source` is the name messages blame (a file name; "tabletop.json" for the embedded scene).
Scene parse_scene(std::string_view json_text, const std::string& source);

// Reads and parses a scene file; messages name `path` as given.
Scene load_scene(const std::filesystem::path& path);

// The paper's test scene (section VI, Fig. 8), embedded at build time from
// assets/scenes/tabletop.json: no file is looked up at run time.
Scene default_scene();
std::string_view default_scene_json();
inline constexpr const char* kDefaultSceneName = "tabletop.json";

}  // namespace slamm::sim
