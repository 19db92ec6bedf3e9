# The `slamm` command-line program.
add_executable(slamm main.cpp bench_learning.cpp bench_robot_sim.cpp cmd_bench.cpp cmd_devices.cpp cmd_discover.cpp cmd_fuse.cpp cmd_preprocess.cpp cmd_run.cpp cmd_sim.cpp)
target_link_libraries(slamm PRIVATE slamm_host CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog slamm_warnings)
# The binary sits at the top of the build folder: build/<preset>/slamm.
set_target_properties(slamm PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
