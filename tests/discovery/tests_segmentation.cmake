# tests of the spectral superpixels and GBH
set(SLAMM_SEGMENTATION_TEST_VIDEO ${CMAKE_CURRENT_LIST_DIR}/moving_rectangles.cpp)
slamm_test(test_segmentation_units "unit" test_segmentation_units.cpp)
target_link_libraries(test_segmentation_units PRIVATE slamm_discovery)
slamm_test(test_spectral_superpixels "unit" test_spectral_superpixels.cpp ${SLAMM_SEGMENTATION_TEST_VIDEO})
target_link_libraries(test_spectral_superpixels PRIVATE slamm_discovery)
slamm_test(test_gbh "unit" test_gbh.cpp ${SLAMM_SEGMENTATION_TEST_VIDEO})
target_link_libraries(test_gbh PRIVATE slamm_discovery)
