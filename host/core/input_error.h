// Bad input from a file: the message names the file and the problem, so the CLI can print it
// as its single error line ("slamm: error: <file>: <problem>").
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace slamm {

class InputError : public std::runtime_error {
 public:
  InputError(const std::filesystem::path& file, const std::string& problem)
      : std::runtime_error(file.string() + ": " + problem), file_(file) {}
  const std::filesystem::path& file() const noexcept { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace slamm
