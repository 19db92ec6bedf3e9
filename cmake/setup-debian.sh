#!/usr/bin/env bash
# Installs every Debian 12 package slamm needs to build, run and test, plus the npm glTF
# validator used by the export tests. Idempotent and non-interactive: safe to run on every CI
# start. Later capabilities add their packages to the lists below, never a second script.
set -euo pipefail

if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive

# Build toolchain.
build=(build-essential cmake ninja-build pkg-config git clang-format)
# Vulkan: loader, headers, lavapipe (software ICD), validation layers, shader tools.
vulkan=(libvulkan-dev vulkan-tools mesa-vulkan-drivers vulkan-validationlayers
        glslang-tools glslang-dev spirv-tools)
# Libraries of the chosen stack.
libs=(libopencv-dev libopencv-contrib-dev libpng-dev libeigen3-dev libglm-dev libcli11-dev
      libspdlog-dev libfmt-dev nlohmann-json3-dev libtinygltf-dev
      libgtest-dev libgmock-dev libbenchmark-dev)
# MuJoCo physics for the simulated world; its CMake config also needs qhull and GL headers.
libs+=(libmujoco-dev libqhull-dev libgl-dev)
# OMPL for the arm's joint-space motion planning (robot/planning).
libs+=(libompl-dev)
# Spectra (header-only sparse eigen-solvers) for D's Nystrom eigenvectors (host/discovery).
libs+=(libspectra-dev)
# ROS1 (issue 7; -DSLAMM_WITH_ROS=OFF builds without): gencpp and genaction generate Baxter's wire
# messages and the trajectory action (robot/ros/msg, robot/ros/action) against the standard
# messages' definitions and headers; roscpp and actionlib speak them, librosbag reads and writes
# bags; rosmaster is the master the ROS tests start on loopback; tf2_msgs is /tf's message
# (`slamm run --ros` publishes the learned objects' poses there).
libs+=(python3-genmsg python3-gencpp libroscpp-core-dev libroscpp-dev libactionlib-dev
       librosbag-dev python3-rosmaster ros-std-msgs ros-geometry-msgs ros-sensor-msgs ros-trajectory-msgs
       ros-actionlib-msgs libstd-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev
       libtrajectory-msgs-dev libactionlib-msgs-dev libtf2-msgs-dev)
# Node.js for the Khronos glTF validator (npm package gltf-validator).
node=()
command -v node >/dev/null 2>&1 || node+=(nodejs)
command -v npm >/dev/null 2>&1 || node+=(npm)

# Peers for the comparisons under tests/peers/ (not needed to build or test): --peers.
peers=()
[ "${1:-}" = "--peers" ] && peers+=(python3-open3d python3-numpy)

$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${build[@]}" "${vulkan[@]}" "${libs[@]}" "${node[@]}" "${peers[@]}"

# The validator lives in the repository's tools/node_modules (not global) so that tests find it
# at a fixed path and a second run is a no-op.
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
if [ ! -f "$here/tools/node_modules/gltf-validator/package.json" ]; then
  (cd "$here/tools" && npm install --no-audit --no-fund --loglevel=error)
fi
echo "slamm: set-up complete"
