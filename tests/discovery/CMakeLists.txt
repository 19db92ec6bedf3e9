# Tests of host/discovery. Split in two files while two people build it side by side.
include(${CMAKE_CURRENT_SOURCE_DIR}/tests_candidates.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/tests_segmentation.cmake)
