// slamm: the command-line entry point. Every failure ends here as one line on stderr and a
// non-zero exit status; libraries throw, they never exit.
#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <exception>

#include "host/app/commands.h"
#include "host/core/interrupt.h"

int main(int argc, char** argv) {
  CLI::App app{"slamm: simultaneous localization, mapping and manipulation on Vulkan compute"};
  app.require_subcommand(1);
  int verbose = 0;
  app.add_flag("-v,--verbose", verbose, "Log details to stderr (-vv: per-iteration tracking)");
  // spdlog's default logger writes to stdout, where the progress line and the summary go.
  spdlog::set_default_logger(spdlog::stderr_color_mt("slamm"));
  app.parse_complete_callback([&] {
    spdlog::set_level(verbose >= 2 ? spdlog::level::trace : verbose == 1 ? spdlog::level::debug : spdlog::level::warn);
  });
  slamm::app::add_devices_command(app);
  slamm::app::add_preprocess_command(app);
  slamm::app::add_bench_command(app);
  slamm::app::add_fuse_command(app);
  slamm::app::add_sim_command(app);
  slamm::app::add_discover_command(app);
  slamm::app::add_run_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const slamm::Interrupted& e) {
    std::fprintf(stderr, "slamm: %s; the files written so far are complete\n", e.what());
    return 130;  // the shell's status for a SIGINT
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slamm: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
