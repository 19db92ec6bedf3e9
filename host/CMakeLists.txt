# Everything that drives the engine and everything CPU-side (DESIGN.md section 3).
add_library(slamm_host STATIC
  core/pose.cpp
  core/stats.cpp
  io/atomic_file.cpp
  io/frame_folder.cpp
  io/image_io.cpp
  io/png_reader.cpp
  io/preview_images.cpp
  slam/preprocess_kernels.cpp
  slam/preprocess_params.cpp
  slam/preprocess_readback.cpp
  slam/preprocess_reference.cpp
  slam/preprocessor.cpp
  slam/synthetic_frame.cpp)
target_include_directories(slamm_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamm_host
  PUBLIC slamm_engine slamm_shaders slamm_gpu_structs slamm_opencv glm::glm fmt::fmt Eigen3::Eigen
  PRIVATE PNG::PNG
  PRIVATE spdlog::spdlog slamm_warnings)

add_subdirectory(app)
