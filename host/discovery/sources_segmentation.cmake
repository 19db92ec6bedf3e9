# target_sources(slamm_discovery PRIVATE ...) of the spectral superpixels and GBH
target_sources(slamm_discovery PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/felzenszwalb_merge.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gbh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/histogram_distance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kmeans.cpp
  ${CMAKE_CURRENT_LIST_DIR}/label_upsampling.cpp
  ${CMAKE_CURRENT_LIST_DIR}/nystrom.cpp
  ${CMAKE_CURRENT_LIST_DIR}/optical_flow.cpp
  ${CMAKE_CURRENT_LIST_DIR}/region_histograms.cpp
  ${CMAKE_CURRENT_LIST_DIR}/spectral_superpixels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/superpixel_merge.cpp
  ${CMAKE_CURRENT_LIST_DIR}/video_graph.cpp
  ${CMAKE_CURRENT_LIST_DIR}/working_video.cpp)
# Spectra's Lanczos solves the sampled block of the Nystrom eigen-decomposition (nystrom.cpp).
target_link_libraries(slamm_discovery PRIVATE Spectra::Spectra)
