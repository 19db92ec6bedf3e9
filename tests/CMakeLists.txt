# slamm's tests. Labels: unit (no device), gpu (runs kernels on the Vulkan device; lavapipe
# here), e2e (the slamm program as a user runs it), slow (minutes, or gigabytes of memory: CI,
# whose two builds take most of its 90 minutes on two cores, skips them; `ctest --preset slow`).
# Every test runs with SLAMM_VALIDATION=require: the Khronos validation layer must be loaded
# and any error it reports fails the test.
include(GoogleTest)

# fresh_seed(): shared by the host and the robot test support, so it depends on neither.
add_library(slamm_test_seed STATIC support/seed.cpp)
target_include_directories(slamm_test_seed PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamm_test_seed PUBLIC GTest::gtest PRIVATE slamm_warnings)

add_library(slamm_test_support STATIC
  support/analytic_scene.cpp
  support/cli.cpp
  support/data.cpp
  support/figures.cpp
  support/gpu_test.cpp
  support/random.cpp
  support/sphere_grid.cpp
  support/synthetic_sequence.cpp
  support/temp_dir.cpp)
target_include_directories(slamm_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(slamm_test_support PUBLIC
  SLAMM_SHARED_DATA_DIR="${SLAMM_SHARED_DATA_DIR}"
  SLAMM_BINARY="$<TARGET_FILE:slamm>")
target_link_libraries(slamm_test_support PUBLIC slamm_host slamm_test_seed nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main PRIVATE slamm_warnings)
add_dependencies(slamm_test_support slamm)

set(SLAMM_TEST_ENV "SLAMM_VALIDATION=require")

# labels: one label, or several joined by "," (e.g. "gpu,slow"). Single-label programs are
# split into one CTest test per GoogleTest case; gtest_discover_tests cannot pass a list-valued
# LABELS through, so multi-label programs run as one CTest test each.
# After the sources, PROPERTIES name value ... adds CTest properties (TIMEOUT, COST) to each test.
function(slamm_test name labels)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "PROPERTIES")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE slamm_test_support nlohmann_json::nlohmann_json slamm_warnings)
  if(labels MATCHES ",")
    string(REPLACE "," ";" label_list "${labels}")
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${label_list}" ENVIRONMENT "${SLAMM_TEST_ENV}" ${arg_PROPERTIES})
  else()
    gtest_discover_tests(${name}
      DISCOVERY_MODE PRE_TEST
      PROPERTIES LABELS "${labels}" ENVIRONMENT "${SLAMM_TEST_ENV}" ${arg_PROPERTIES})
  endif()
endfunction()

slamm_test(test_engine_unit "unit" engine/test_device_choice.cpp)
slamm_test(test_shared_layout "unit" engine/test_shared_layout.cpp)
slamm_test(test_io "unit" host/test_io.cpp)
slamm_test(test_pose "unit" host/test_pose.cpp)
slamm_test(test_worker_pool "unit" host/test_worker_pool.cpp)
slamm_test(test_mesh_components "unit" host/test_mesh_components.cpp)
slamm_test(test_circle_fit "unit" host/test_circle_fit.cpp)
slamm_test(test_contour_alignment "unit" host/test_contour_alignment.cpp)
slamm_test(test_robot_exclusion "unit" host/test_robot_exclusion.cpp)
slamm_test(test_model_error "unit" host/test_model_error.cpp)
slamm_test(test_datasets "unit" host/test_datasets.cpp)
slamm_test(test_trajectory_metrics "unit" host/test_trajectory_metrics.cpp)
slamm_test(test_engine_gpu "gpu" engine/test_engine_gpu.cpp)
slamm_test(test_large_buffer "gpu,slow" engine/test_large_buffer.cpp)
slamm_test(test_preprocess_gpu "gpu" host/test_preprocess_gpu.cpp)
slamm_test(test_tsdf_fusion_gpu "gpu" host/test_tsdf_fusion_gpu.cpp)
slamm_test(test_raycast_gpu "gpu" host/test_raycast_gpu.cpp)
slamm_test(test_icp_gpu "gpu" host/test_icp_gpu.cpp)
slamm_test(test_scene_slam_gpu "gpu" host/test_scene_slam_gpu.cpp)
slamm_test(test_levelset_gpu "gpu" host/test_levelset_gpu.cpp)
slamm_test(test_object_model_2d "unit" host/test_object_model_2d.cpp)
slamm_test(test_motion_gpu "gpu" host/test_motion_gpu.cpp)
slamm_test(test_object_model_gpu "gpu" host/test_object_model_gpu.cpp)
slamm_test(test_object_appearance_gpu "gpu" host/test_object_appearance_gpu.cpp)
slamm_test(test_candidate_verdicts "unit" host/test_candidate_verdicts.cpp)
# A grasp that loses its object (CommandQueue over the simulated robot: planner and physics).
slamm_test(test_grasp_drop "unit" host/test_grasp_drop.cpp)
slamm_test(test_grasp_follower "unit" host/test_grasp_follower.cpp)
slamm_test(test_marching_cubes "unit" host/test_marching_cubes.cpp)
slamm_test(test_mesh_views "unit" host/test_mesh_views.cpp)
slamm_test(test_mesh_files "unit" host/test_mesh_files.cpp)
# The export tests run the Khronos glTF validator (npm gltf-validator in tools/node_modules,
# installed by cmake/setup-debian.sh) through Node and fail, not skip, when either is missing.
find_program(NODE node)
slamm_test(test_cli "e2e" e2e/test_cli.cpp)
slamm_test(test_bench_cli "e2e,slow" e2e/test_bench_cli.cpp)
slamm_test(test_fuse_cli "e2e" e2e/test_fuse_cli.cpp)
# The real data set with defaults (~30 s): issue 3's tracking bar.
slamm_test(test_fuse_real "e2e,slow" e2e/test_fuse_real.cpp)
slamm_test(test_sim_cli "e2e" e2e/test_sim_cli.cpp)
# The whole loop on the default scene: minutes of simulated exploring and poking.
slamm_test(test_run_cli "e2e,slow" e2e/test_run_cli.cpp)
slamm_test(test_run_interrupt "e2e,slow" e2e/test_run_interrupt.cpp)
# The whole loop on the small scene (one box, one sheet): a few minutes, so not slow - the suite's
# one run of the loop in both of CI's builds. COST: started first, the short tests fill the
# other core beside it.
slamm_test(test_run_small_scene "e2e" e2e/test_run_small_scene.cpp PROPERTIES TIMEOUT 1500 COST 300)
# A grasp that loses its object, in the whole loop (one figure, too slippery to hold): ~1.5 min.
slamm_test(test_run_grasp_drop "e2e" e2e/test_run_grasp_drop.cpp PROPERTIES TIMEOUT 1500 COST 150)
# The loop on a recorded sequence (slamm run --dataset / --bag): a 465-frame simulated demo.
slamm_test(test_run_recorded "e2e,slow" e2e/test_run_recorded.cpp)
# The whole loop on the second scene (assets/scenes/workbench.json).
slamm_test(test_run_workbench "e2e,slow" e2e/test_run_workbench.cpp)
foreach(t test_run_workbench test_run_interrupt test_run_small_scene test_run_grasp_drop)
  target_compile_definitions(${t} PRIVATE SLAMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The whole-loop runs on the full scenes take 10-20 minutes alone on lavapipe here (slow: CI
# skips them); two of them beside each other take about twice that, past the presets' 15 minutes.
# COST: the longest start first, so that the short tests fill the other core around them
# instead of one whole-loop run being left alone at the end (a clean checkout has no cost data).
set_tests_properties(test_run_cli test_run_workbench test_run_interrupt test_run_recorded PROPERTIES TIMEOUT 1800)
set_tests_properties(test_run_cli test_run_workbench PROPERTIES COST 600)
set_tests_properties(test_run_recorded PROPERTIES COST 400)
set_tests_properties(test_run_interrupt PROPERTIES COST 150)
foreach(t test_mesh_files test_fuse_cli test_run_cli test_run_interrupt test_run_workbench test_run_small_scene
          test_run_grasp_drop)
  target_compile_definitions(${t} PRIVATE
    SLAMM_NODE="${NODE}"
    SLAMM_VALIDATE_GLTF="${CMAKE_CURRENT_SOURCE_DIR}/tools/validate_gltf.mjs")
endforeach()

# Not a test: writes the synthetic sequence for reproducing tracking problems by hand.
add_executable(slamm_write_synthetic tools/write_synthetic.cpp)
target_link_libraries(slamm_write_synthetic PRIVATE slamm_test_support slamm_warnings)
# The simulated world (robot/sim): scene description and MuJoCo physics.
slamm_test(test_scene_description "unit" robot/test_scene_description.cpp)
slamm_test(test_physics "unit" robot/test_physics.cpp)
slamm_test(test_shape_geometry "unit" robot/test_shape_geometry.cpp)
foreach(t test_scene_description test_physics test_shape_geometry)
  target_link_libraries(${t} PRIVATE slamm_sim)
endforeach()
target_compile_definitions(test_scene_description PRIVATE SLAMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Robot kinematics (robot/kinematics -> slamm_robot): description, FK/DH/Jacobian, IK.
slamm_test(test_robot_description "unit" robot/test_robot_description.cpp)
slamm_test(test_robot_kinematics "unit" robot/test_robot_kinematics.cpp)
slamm_test(test_robot_ik "unit" robot/test_robot_ik.cpp)
foreach(t test_robot_description test_robot_kinematics test_robot_ik)
  target_link_libraries(${t} PRIVATE slamm_robot)
endforeach()
target_compile_definitions(test_robot_description PRIVATE SLAMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The simulated robot (robot/sim with Baxter in MuJoCo) and the hardware interface
# (robot/hardware). These link no host code, so they build without the engine and shaders.
add_library(slamm_robot_test_support STATIC robot/support/arm_motion.cpp)
target_include_directories(slamm_robot_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamm_robot_test_support
  PUBLIC GTest::gtest slamm_sim_robot slamm_test_seed
  PRIVATE slamm_warnings)
function(slamm_robot_test name labels)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE slamm_robot_test_support GTest::gtest_main slamm_warnings)
  gtest_discover_tests(${name}
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${labels}" ENVIRONMENT "${SLAMM_TEST_ENV}")
endfunction()
slamm_robot_test(test_sim_robot_model "unit" robot/test_sim_robot_model.cpp)
slamm_robot_test(test_sim_arm_poke "unit" robot/test_sim_arm_poke.cpp)
slamm_robot_test(test_sim_grasp "unit" robot/test_sim_grasp.cpp)
slamm_robot_test(test_sim_tracking "unit" robot/test_sim_tracking.cpp)
slamm_robot_test(test_robot_safety "unit" robot/test_robot_safety.cpp)
slamm_robot_test(test_joint_trajectory "unit" robot/test_joint_trajectory.cpp)
# Plans executed on the simulated robot (every object of the default scene: ~15 s in the dev
# preset, so unit).
slamm_robot_test(test_plan_execution "unit" robot/test_plan_execution.cpp)
target_link_libraries(test_plan_execution PRIVATE slamm_planning)
# The simulated head camera (host/sim): GPU ray tracing of the scene and the depth noise model.
slamm_test(test_sim_render_gpu "gpu" host/test_sim_render_gpu.cpp)
slamm_test(test_sim_depth_noise_gpu "gpu" host/test_sim_depth_noise_gpu.cpp)
# The paper decal: no physics body, and its pixels unchanged by a poke of the object nearest it.
slamm_test(test_sim_decal_gpu "gpu" host/test_sim_decal_gpu.cpp)
# The robot's self-mask for motion verification, rendered from its joint state.
slamm_test(test_robot_self_mask_gpu "gpu" host/test_robot_self_mask_gpu.cpp)
# Manipulation planning (robot/planning -> slamm_planning): exact convex distances, the arm's
# collision checker, grasp/poke generation, OMPL plans on the default scene, timing. These link
# GoogleTest directly instead of going through slamm_test: its support library brings in
# slamm_host (and with it the GPU side and the slamm binary), which robot/ tests never need.
# test_manipulation_planning runs as one CTest test: its cases share the plans of the whole
# scene, made once per process (about 15 s in the dev preset, 50 ms in release).
foreach(t test_collision_geometry test_manipulation_planning)
  add_executable(${t} robot/${t}.cpp)
  target_link_libraries(${t} PRIVATE slamm_planning GTest::gtest_main slamm_warnings)
endforeach()
gtest_discover_tests(test_collision_geometry DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS "unit" ENVIRONMENT "${SLAMM_TEST_ENV}")
add_test(NAME test_manipulation_planning COMMAND test_manipulation_planning)
set_tests_properties(test_manipulation_planning PROPERTIES LABELS "unit" ENVIRONMENT "${SLAMM_TEST_ENV}")
# Appearance discovery (host/discovery -> slamm_discovery).
add_subdirectory(discovery)

# ROS1 (issue 7), as C++17 (ROS's headers do not compile as C++20): the declared messages
# against the real robot's sums, and the real-robot backend against `slamm sim --ros` over a
# master the test starts (label ros: they need rosmaster, and spawn slamm).
if(SLAMM_WITH_ROS)
  add_executable(test_baxter_msgs ros/test_baxter_msgs.cpp)
  set_target_properties(test_baxter_msgs PROPERTIES CXX_STANDARD 17)
  target_link_libraries(test_baxter_msgs PRIVATE slamm_ros_msgs PkgConfig::ROSCPP GTest::gtest_main)
  gtest_discover_tests(test_baxter_msgs DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "unit")

  add_executable(test_ros_robot ros/test_ros_robot.cpp ros/ros_test_graph.cpp)
  set_target_properties(test_ros_robot PROPERTIES CXX_STANDARD 17)
  target_include_directories(test_ros_robot PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_ros_robot PRIVATE SLAMM_BINARY="$<TARGET_FILE:slamm>")
  target_link_libraries(test_ros_robot PRIVATE slamm_ros_robot slamm_ros_node slamm_sim_robot slamm_ros_msgs
                                               PkgConfig::ROSCPP PkgConfig::ACTIONLIB GTest::gtest_main slamm_warnings)
  add_dependencies(test_ros_robot slamm)
  gtest_discover_tests(test_ros_robot DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "ros" TIMEOUT 300)

  add_executable(test_ros_camera ros/test_ros_camera.cpp ros/ros_test_graph.cpp)
  set_target_properties(test_ros_camera PROPERTIES CXX_STANDARD 17)
  target_include_directories(test_ros_camera PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(test_ros_camera PRIVATE SLAMM_BINARY="$<TARGET_FILE:slamm>")
  target_link_libraries(test_ros_camera PRIVATE slamm_host slamm_ros_camera slamm_ros_node slamm_sim slamm_ros_msgs
                                                PkgConfig::ROSCPP GTest::gtest_main slamm_warnings)
  add_dependencies(test_ros_camera slamm)
  # The simulated camera renders through the engine: the validation layer's rule holds for it too.
  gtest_discover_tests(test_ros_camera DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "ros" TIMEOUT 300 ENVIRONMENT "${SLAMM_TEST_ENV}")

  # Bags need no master: slamm sim --out-bag, slamm fuse on bags, and bags written here.
  add_executable(test_ros_bag ros/test_ros_bag.cpp)
  set_target_properties(test_ros_bag PROPERTIES CXX_STANDARD 17)
  target_link_libraries(test_ros_bag PRIVATE slamm_test_support slamm_ros_bag slamm_rosbag slamm_warnings)
  gtest_discover_tests(test_ros_bag DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "ros" TIMEOUT 600 ENVIRONMENT "${SLAMM_TEST_ENV}")

  # `slamm run --ros` against `slamm sim --ros` over a master the test starts: the same objects as
  # the in-process run, and the run's stop when the robot dies (minutes: slow).
  add_executable(test_run_ros ros/test_run_ros.cpp ros/ros_test_graph.cpp)
  target_compile_definitions(test_run_ros PRIVATE SLAMM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(test_run_ros PRIVATE slamm_test_support GTest::gtest_main slamm_warnings)
  add_dependencies(test_run_ros slamm)
  add_test(NAME test_run_ros COMMAND test_run_ros)
  set_tests_properties(test_run_ros PROPERTIES LABELS "ros;e2e;slow" TIMEOUT 1200 COST 400 ENVIRONMENT "${SLAMM_TEST_ENV}")
endif()

