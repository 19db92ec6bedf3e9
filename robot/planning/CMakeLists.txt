# slamm_planning: manipulation planning (paper section III-B) - grasp and poke generation on
# an object's box, collision checking of the arm against the scene and itself (exact convex
# distances), OMPL joint-space planning, straight Cartesian lines by IK, time
# parameterisation and the grasped object's view trajectory. Never includes host/ or engine/.
add_library(slamm_planning STATIC
  cartesian_line.cpp
  collision_checker.cpp
  convex.cpp
  distance.cpp
  grasp_generator.cpp
  grasp_plan.cpp
  gripper_geometry.cpp
  joint_space_planner.cpp
  manipulation_planner.cpp
  plan.cpp
  plan_commands.cpp
  plan_timing.cpp
  planning_context.cpp
  planning_scene.cpp
  poke_generator.cpp
  poke_plan.cpp
  robot_collision_model.cpp
  target_box.cpp
  time_parameterization.cpp
  underside_view.cpp
  view_trajectory.cpp)
target_include_directories(slamm_planning PUBLIC ${PROJECT_SOURCE_DIR})
# slamm_sim for the scene types and table geometry only (the planner never touches MuJoCo);
# slamm_hardware for the command types a plan becomes (plan_commands).
target_link_libraries(slamm_planning
  PUBLIC slamm_robot slamm_sim slamm_hardware Eigen3::Eigen
  PRIVATE slamm_ompl slamm_warnings)
# As slamm_robot: Eigen's fixed-size code is ~10x slower at -O0, and collision checks run in
# the planner's inner loop.
target_compile_options(slamm_planning PRIVATE $<$<CONFIG:Debug>:-Og>)
