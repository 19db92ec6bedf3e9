# D, appearance-based object discovery, and the baselines it is measured against (DESIGN.md
# section 5). Its sources are listed in two files while two people build it side by side:
# sources_candidates.cmake (candidates, evaluation, Felzenszwalb-Huttenlocher, the CLI job) and
# sources_segmentation.cmake (spectral spatio-temporal superpixels, GBH).
add_library(slamm_discovery STATIC video_segmentation.cpp)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources_candidates.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sources_segmentation.cmake)
target_include_directories(slamm_discovery PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamm_discovery
  PUBLIC slamm_opencv Eigen3::Eigen
  PRIVATE spdlog::spdlog nlohmann_json::nlohmann_json slamm_warnings)
