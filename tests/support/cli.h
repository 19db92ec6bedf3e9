// Runs the built `slamm` binary as a user would, capturing its exit status and both streams.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace slamm::test {

struct CliResult {
  int status = -1;  // exit status, or -1 when it did not exit normally (a crash)
  std::string out;
  std::string err;
  // The stderr lines, for the "exactly one line" rule of CLI errors.
  int err_lines() const;
};

// `env` is prepended as shell assignments ("SLAMM_DEVICE=foo"); args are passed verbatim to sh.
CliResult run_slamm(const std::string& args, const std::string& env = "");

// The CLI's error contract: a non-zero exit (not a crash), exactly one line on stderr,
// "slamm: error: ..." naming `needle`.
void expect_one_line_error(const CliResult& r, const std::string& needle);

// A JSON file the CLI wrote (metrics.json, objects.json, ...), parsed; throws when unreadable.
nlohmann::json read_json(const std::filesystem::path& path);

}  // namespace slamm::test
