cmake_minimum_required(VERSION 3.25)
project(slamm VERSION 0.1.0 LANGUAGES CXX)

# slamm: Simultaneous Localization, Mapping and Manipulation on a Vulkan compute engine.
# Layout and dependency direction follow DESIGN.md section 3: host -> engine, host -> robot;
# engine depends on nothing of the others.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(SLAMM_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(SLAMM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SLAMM_BUILD_TESTS "Build the test suite" ON)
option(SLAMM_WITH_ROS "Build the ROS1 parts (robot/ros: Baxter's wire messages, the ROS backends; issue 7)" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SlammWarnings)
include(SlammSanitizers)
include(SlammDependencies)
include(SlammShaders)

# The shared data set lives beside the checkout (../shared/data); tests read it in place.
set(SLAMM_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder holding the real RGB-D data sets used by the tests")

add_subdirectory(engine)
add_subdirectory(shaders)
add_subdirectory(robot)
add_subdirectory(host)

if(SLAMM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
