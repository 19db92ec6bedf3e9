# The hardware interface (DESIGN.md section 3, "robot"): one contract, RobotInterface, with the
# shared safety layer, and its backends.
#   slamm_hardware   the contract, trajectories, typed results, safety: no physics, no ROS
#   slamm_sim_robot  SimRobot, the MuJoCo backend
# The real robot's backend (ROS1) is robot/ros's slamm_ros_robot, linking slamm_hardware only.
add_library(slamm_hardware STATIC
  command_result.cpp
  joint_trajectory.cpp
  robot_interface.cpp
  safety.cpp)
target_include_directories(slamm_hardware PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamm_hardware
  PUBLIC slamm_robot Eigen3::Eigen
  PRIVATE fmt::fmt slamm_warnings)

add_library(slamm_sim_robot STATIC
  scene_safety.cpp
  sim_motions.cpp
  sim_robot.cpp)
target_link_libraries(slamm_sim_robot
  PUBLIC slamm_hardware slamm_sim
  PRIVATE fmt::fmt slamm_warnings)
