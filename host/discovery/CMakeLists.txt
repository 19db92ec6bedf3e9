# D, appearance-based object discovery, and the baselines it is measured against (DESIGN.md
# section 5). The CLI job that runs them (host/pipeline/discover_job) is in slamm_host, which
# links this library; this one needs no engine and no I/O.
add_library(slamm_discovery STATIC
  # Shared by every method: input checks, the method registry, candidates (support plane,
  # object size, contours, 3D shape), the paper's evaluation and LIBSVX's, overlays and the
  # precision/recall plot.
  video_segmentation.cpp
  segment_video.cpp
  support_plane.cpp
  candidates.cpp
  pixel_pr.cpp
  supervoxel_metrics.cpp
  overlay.cpp
  pr_plot.cpp
  # Felzenszwalb-Huttenlocher per frame (OpenCV ximgproc).
  fh_segmentation.cpp
  # D: spatio-temporal spectral superpixels and their merge.
  optical_flow.cpp
  working_video.cpp
  video_graph.cpp
  nystrom.cpp
  kmeans.cpp
  label_upsampling.cpp
  spectral_superpixels.cpp
  superpixel_merge.cpp
  # GBH: hierarchical graph-based video segmentation.
  felzenszwalb_merge.cpp
  histogram_distance.cpp
  region_histograms.cpp
  gbh.cpp)
target_include_directories(slamm_discovery PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamm_discovery
  PUBLIC slamm_opencv Eigen3::Eigen
  # Spectra's Lanczos solves the sampled block of the Nystrom eigen-decomposition (nystrom.cpp).
  PRIVATE Spectra::Spectra spdlog::spdlog nlohmann_json::nlohmann_json slamm_warnings)
