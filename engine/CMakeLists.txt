# The Vulkan compute engine. Knows nothing of SLAM; depends only on Vulkan, fmt and spdlog.
add_library(slamm_engine STATIC
  buffer.cpp
  context.cpp
  device_choice.cpp
  device_info.cpp
  error.cpp
  image.cpp
  instance.cpp
  kernel.cpp
  library_pinning.cpp
  stream.cpp
  texel_view.cpp
  timeline.cpp
  timestamps.cpp
  transfer.cpp
  validation.cpp)
target_include_directories(slamm_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamm_engine
  PUBLIC Vulkan::Vulkan fmt::fmt
  PRIVATE spdlog::spdlog slamm_warnings ${CMAKE_DL_LIBS})
