# Every external dependency is found here, once, from Debian 12's packages
# (see cmake/setup-debian.sh for the package names).
find_package(Vulkan 1.3 REQUIRED COMPONENTS glslangValidator)
find_program(SLAMM_SPIRV_VAL spirv-val REQUIRED)
# ximgproc (libopencv-contrib-dev): Felzenszwalb-Huttenlocher graph segmentation, a baseline of
# appearance discovery; video: optical flow for its temporal edges (host/discovery).
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs ximgproc video)
# libpng directly for reading data sets: its simplified API reports errors as text instead of
# printing them to stderr (as OpenCV's decoder lets it), so a corrupt PNG is one clean error.
find_package(PNG 1.6 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Spectra (header-only Lanczos/Arnoldi on Eigen matrices) solves the sampled sparse block of D's
# Nystrom eigen-decomposition (host/discovery). Debian installs its config under share/spectra.
find_package(Spectra 1.0 REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
# tinygltf writes the .glb exports; Debian ships it as a shared library, so no translation unit
# may define TINYGLTF_IMPLEMENTATION.
find_package(TinyGLTF REQUIRED)
# MuJoCo simulates the table-top world (robot/sim). Its package config names the libqhull_r
# headers and calls find_dependency(OpenGL), so libqhull-dev and libgl-dev must be installed
# beside libmujoco-dev (which does not pull them in). mujoco::mujoco's include dirs are SYSTEM.
find_package(mujoco 2.2 REQUIRED)
# OMPL plans the arm's joint-space motions (robot/planning). Its config sets OMPL_INCLUDE_DIRS
# and OMPL_LIBRARIES but defines no imported target (wrapped below); its pkg-config file is
# broken (-std=c++14, a NOTFOUND link dir), so it is not used.
find_package(ompl 1.5 REQUIRED)
if(SLAMM_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()

# OpenCV's CMake config exposes include dirs and plain library names, not one imported target.
add_library(slamm_opencv INTERFACE)
target_include_directories(slamm_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(slamm_opencv INTERFACE ${OpenCV_LIBS})

# OMPL (and the Boost headers it includes) as SYSTEM includes, so that -Werror applies to our
# code only. Only libompl itself is linked: OMPL_LIBRARIES also names the libboost_serialization,
# _filesystem and _system .so development links, which libompl-dev does not pull in (only the
# versioned runtime libraries, which libompl.so already lists as NEEDED).
find_library(SLAMM_OMPL_LIBRARY NAMES ompl PATHS ${OMPL_LIBRARY_DIRS} NO_DEFAULT_PATH REQUIRED)
add_library(slamm_ompl INTERFACE)
target_include_directories(slamm_ompl SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
target_link_libraries(slamm_ompl INTERFACE ${SLAMM_OMPL_LIBRARY})
