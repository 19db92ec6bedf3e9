# Tests of host/discovery: candidates, evaluation, FH, the spectral superpixels, GBH and
# `slamm discover`. Two synthetic inputs: a ray-cast table with a box, a flat patch and a floor
# patch; and coloured rectangles moving over a textured background.
add_library(slamm_discovery_test_scenes STATIC synthetic_table.cpp moving_rectangles.cpp)
target_include_directories(slamm_discovery_test_scenes PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(slamm_discovery_test_scenes PUBLIC slamm_discovery PRIVATE slamm_warnings)
slamm_test(test_discovery_candidates "unit" test_discovery_candidates.cpp)
slamm_test(test_discovery_metrics "unit" test_discovery_metrics.cpp)
slamm_test(test_fh_segmentation "unit" test_fh_segmentation.cpp)
slamm_test(test_discovery_input "unit" test_discovery_input.cpp)
slamm_test(test_segmentation_units "unit" test_segmentation_units.cpp)
slamm_test(test_spectral_superpixels "unit" test_spectral_superpixels.cpp)
slamm_test(test_gbh "unit" test_gbh.cpp)
slamm_test(test_discover_cli "e2e" test_discover_cli.cpp)
# Issue 5's figures on the default scene (sim explore of 10 frames, discover with defaults);
# slow: 4 minutes under the sanitizers.
slamm_test(test_discover_targets "e2e,slow" test_discover_targets.cpp)
foreach(t test_discovery_candidates test_discovery_metrics test_fh_segmentation test_discovery_input
          test_segmentation_units test_spectral_superpixels test_gbh test_discover_cli test_discover_targets)
  target_link_libraries(${t} PRIVATE slamm_discovery slamm_discovery_test_scenes)
endforeach()
