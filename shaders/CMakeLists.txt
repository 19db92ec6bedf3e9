# Every compute shader of slamm, compiled, validated and embedded (cmake/SlammShaders.cmake).
# One operator per file, grouped by stage; include/ holds what GLSL and C++ share.
slamm_add_shaders(
  TARGET slamm_shaders
  ROOT ${CMAKE_CURRENT_SOURCE_DIR}
  INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/include
  SOURCES
    preprocess/depth_to_metres.comp
    preprocess/bilateral.comp
    preprocess/pyramid_down.comp
    preprocess/vertex_map.comp
    preprocess/normal_map.comp
    preprocess/intensity.comp
    fusion/depth_tiles.comp
    fusion/cull_bricks.comp
    fusion/brick_dispatch.comp
    fusion/integrate.comp
    raycast/ray_ranges.comp
    raycast/raycast.comp
    tracking/icp_mark_reference.comp
    tracking/icp_reduce.comp
    levelset/levelset_evolve.comp
    levelset/levelset_heaviside.comp
    verify/motion_diff.comp
    sim/render.comp
    sim/depth_noise.comp
    test/affine.comp
    test/address_rewrite.comp
    test/image_scale.comp
    test/texel_affine.comp)
# The shared C++/GLSL structs (shaders/include/*.h) are included as "preprocess_push.h" etc.
add_library(slamm_gpu_structs INTERFACE)
target_include_directories(slamm_gpu_structs INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(slamm_gpu_structs INTERFACE glm::glm)
