# Everything that drives the engine and everything CPU-side (DESIGN.md section 3).
add_library(slamm_host STATIC
  core/interrupt.cpp
  core/worker_pool.cpp
  core/pose.cpp
  core/progress_line.cpp
  core/stats.cpp
  core/circle_fit.cpp
  io/atomic_file.cpp
  io/frame_folder.cpp
  io/frame_read_ahead.cpp
  io/gltf_writer.cpp
  io/image_io.cpp
  io/ply_writer.cpp
  io/png_reader.cpp
  io/preview_images.cpp
  io/rgbd_dataset.cpp
  io/text_lines.cpp
  io/trajectory_io.cpp
  io/tum_dataset.cpp
  mesh/marching_cubes.cpp
  mesh/mesh_components.cpp
  mesh/mesh_views.cpp
  mesh/marching_cubes_tables.cpp
  objects/colour_histograms.cpp
  objects/contour_alignment.cpp
  objects/object_appearance.cpp
  objects/level_set.cpp
  objects/level_set_kernels.cpp
  objects/level_set_params.cpp
  objects/level_set_reference.cpp
  objects/mask_image.cpp
  objects/object_learner.cpp
  objects/object_model.cpp
  objects/object_pixels.cpp
  objects/robot_exclusion.cpp
  objects/signed_distance.cpp
  objects/tracking_domain.cpp
  pipeline/candidate_box.cpp
  pipeline/discover_job.cpp
  pipeline/discovery_input.cpp
  pipeline/discovery_report.cpp
  pipeline/fuse_job.cpp
  pipeline/model_box.cpp
  pipeline/model_error.cpp
  pipeline/grasp_follower.cpp
  pipeline/motion_watch.cpp
  pipeline/object_export.cpp
  pipeline/object_report.cpp
  pipeline/object_stage_timings.cpp
  pipeline/run_figures.cpp
  pipeline/recorded_run.cpp
  pipeline/run_discovery.cpp
  pipeline/command_queue.cpp
  pipeline/run_job.cpp
  pipeline/sim_bench.cpp
  pipeline/sim_job.cpp
  pipeline/summary_json.cpp
  slam/icp_params.cpp
  slam/icp_reference.cpp
  slam/icp_system.cpp
  slam/icp_tracker.cpp
  slam/preprocess_kernels.cpp
  slam/preprocess_params.cpp
  slam/preprocess_readback.cpp
  slam/preprocess_reference.cpp
  slam/preprocessor.cpp
  slam/synthetic_frame.cpp
  slam/raycaster.cpp
  slam/reference_pyramid.cpp
  slam/scene_slam.cpp
  slam/tsdf_integrator.cpp
  slam/tsdf_reference.cpp
  slam/tsdf_view.cpp
  slam/tsdf_volume.cpp
  slam/volume_fit.cpp
  slam/trajectory_metrics.cpp
  sim/head_camera.cpp
  sim/render_bench.cpp
  sim/render_reference.cpp
  sim/render_world.cpp
  sim/robot_appearance.cpp
  sim/scene_renderer.cpp
  sim/sim_primitives.cpp
  verify/candidate_footprint.cpp
  verify/candidate_verdicts.cpp
  verify/motion_contours.cpp
  verify/motion_detector.cpp
  verify/motion_reference.cpp
  verify/robot_self_mask.cpp)
target_include_directories(slamm_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamm_host
  PUBLIC slamm_engine slamm_shaders slamm_gpu_structs slamm_opencv glm::glm fmt::fmt Eigen3::Eigen
  PRIVATE PNG::PNG
  PRIVATE TinyGLTF::TinyGLTF
  PRIVATE spdlog::spdlog nlohmann_json::nlohmann_json slamm_warnings)
# The simulated head camera (host/sim) renders the world robot/ describes: host -> robot.
target_link_libraries(slamm_host PUBLIC slamm_sim slamm_robot)
# `slamm sim` (pipeline/sim_job) drives the simulated Baxter and plans its pokes and grasps.
target_link_libraries(slamm_host PUBLIC slamm_sim_robot slamm_planning)
# `slamm discover` (pipeline/discover_job) runs appearance discovery, which needs no engine.
target_link_libraries(slamm_host PUBLIC slamm_discovery)
# ROS1 (issue 7): `slamm sim --ros` (pipeline/sim_ros_job) puts the simulated Baxter and its camera
# on the wire through robot/ros; rosbags are data sets (io/bag_dataset) and `slamm sim --out-bag`
# records one; io/ros_camera takes a live camera's frames; `slamm run --ros` (pipeline/ros_session)
# runs the loop on the robot and camera over ROS.
if(SLAMM_WITH_ROS)
  target_sources(slamm_host PRIVATE pipeline/sim_ros_job.cpp io/bag_dataset.cpp io/ros_camera.cpp
                                    pipeline/ros_session.cpp)
  target_link_libraries(slamm_host PUBLIC slamm_ros_sim slamm_ros_bag slamm_ros_camera slamm_ros_robot slamm_ros_status)
  target_compile_definitions(slamm_host PUBLIC SLAMM_WITH_ROS=1)
endif()

add_subdirectory(discovery)
add_subdirectory(app)
