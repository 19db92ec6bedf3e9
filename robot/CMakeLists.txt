# The robot side (DESIGN.md section 3): never includes host/ or engine/.
#   kinematics/  Baxter model (assets/robot/baxter.json), forward kinematics, IK  -> slamm_robot
#   sim/         scene description and the MuJoCo physics world               -> slamm_sim
#   hardware/    RobotInterface, the safety layer, the simulated backend
#                                                 -> slamm_hardware, slamm_sim_robot
#   planning/    grasp/poke generation, collision checking, OMPL, trajectories -> slamm_planning
#   ros/         ROS1 (SLAMM_WITH_ROS): Baxter's wire messages, the real-robot backend and the
#                simulated Baxter on the wire           -> slamm_ros_msgs, slamm_ros_robot, ...
add_subdirectory(kinematics)
add_subdirectory(sim)
add_subdirectory(hardware)
add_subdirectory(planning)
if(SLAMM_WITH_ROS)
  add_subdirectory(ros)
endif()
