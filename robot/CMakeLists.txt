# The robot side (DESIGN.md section 3): never includes host/ or engine/.
#   kinematics/  Baxter model (assets/robot/baxter.json), forward kinematics, IK  -> slamm_robot
#   sim/         scene description and the MuJoCo physics world               -> slamm_sim
add_subdirectory(kinematics)
add_subdirectory(sim)
