// The slamm CLI's subcommands; each file registers one on the CLI11 app.
#pragma once

#include <CLI/CLI.hpp>

namespace slamm::app {

void add_devices_command(CLI::App& app);
void add_preprocess_command(CLI::App& app);
void add_bench_command(CLI::App& app);
void add_fuse_command(CLI::App& app);
void add_sim_command(CLI::App& app);
void add_discover_command(CLI::App& app);
void add_run_command(CLI::App& app);

}  // namespace slamm::app
