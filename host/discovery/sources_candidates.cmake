# Candidates (support plane, object size, contours, 3D shape), the paper's evaluation and LIBSVX's,
# Felzenszwalb-Huttenlocher, the method registry and the overlays. The CLI job that runs them
# (host/pipeline/discover_job) is in slamm_host, which links this library.
target_sources(slamm_discovery PRIVATE
  candidates.cpp
  fh_segmentation.cpp
  overlay.cpp
  pixel_pr.cpp
  segment_video.cpp
  support_plane.cpp
  supervoxel_metrics.cpp)
