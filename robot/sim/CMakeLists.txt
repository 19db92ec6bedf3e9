# The simulated table-top world (DESIGN.md section 5, "Robot"): the scene description
# (assets/scenes/*.json) and the MuJoCo physics world built from it. Never includes host/ or
# engine/: host renders the camera from the world state exposed here.

# The default scene is compiled in, so `slamm run` needs no asset files at run time.
set(default_scene ${PROJECT_SOURCE_DIR}/assets/scenes/tabletop.json)
set(default_scene_cpp ${CMAKE_CURRENT_BINARY_DIR}/default_scene_json.cpp)
add_custom_command(
  OUTPUT ${default_scene_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${default_scene} -DOUTPUT=${default_scene_cpp}
          -DSOURCE=assets/scenes/tabletop.json -DNAMESPACE=slamm::sim
          -DFUNCTION=default_scene_json -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${default_scene} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding assets/scenes/tabletop.json"
  VERBATIM)

add_library(slamm_sim STATIC
  camera_fields.cpp
  json_reader.cpp
  mjcf_format.cpp
  mjcf_writer.cpp
  physics_world.cpp
  robot_joints.cpp
  robot_mjcf.cpp
  scene.cpp
  scene_checks.cpp
  scene_fields.cpp
  scene_parser.cpp
  shape_geometry.cpp
  shape_sdf.cpp
  table_workspace.cpp
  ${default_scene_cpp})
target_include_directories(slamm_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamm_sim
  PUBLIC Eigen3::Eigen mujoco::mujoco slamm_robot
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt slamm_warnings)
