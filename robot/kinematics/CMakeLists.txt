# slamm_robot: the Baxter model (assets/robot/baxter.json, embedded at build time), forward
# kinematics (URDF chain and the published DH chain), the geometric Jacobian, damped-least-
# squares IK and its timing. Depends on Eigen and nlohmann-json only: never on host/ or engine/.
set(description_json ${PROJECT_SOURCE_DIR}/assets/robot/baxter.json)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_baxter_json.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${description_json} -DOUTPUT=${embedded_cpp}
          -DNAMESPACE=slamm::robot -DFUNCTION=embedded_baxter_json
          -DSOURCE=assets/robot/baxter.json
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${description_json} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding assets/robot/baxter.json"
  VERBATIM)

add_library(slamm_robot STATIC
  description.cpp
  robot_model.cpp
  forward_kinematics.cpp
  dh_chain.cpp
  jacobian.cpp
  ik.cpp
  ik_bench.cpp
  sampling.cpp
  transforms.cpp
  workspace.cpp
  ${embedded_cpp})
target_include_directories(slamm_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamm_robot
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json slamm_warnings)
# Eigen's small fixed-size expressions run ~10x slower unoptimised (-O0): the 1000-pose IK test
# took 40 s in the dev preset. -Og keeps the code debuggable and the sanitizers on.
target_compile_options(slamm_robot PRIVATE $<$<CONFIG:Debug>:-Og>)
