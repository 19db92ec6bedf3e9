// A scene file that cannot be used. The message is one line, "<file>: <key path>: <problem>"
// (e.g. "tabletop.json: objects[3].size: must be positive"), so that the CLI prints it as its
// single error line and the author knows exactly which value to fix.
#pragma once

#include <stdexcept>
#include <string>

namespace slamm::sim {

class SceneError : public std::runtime_error {
 public:
  SceneError(const std::string& source, const std::string& key_path, const std::string& problem)
      : std::runtime_error(source + ": " + (key_path.empty() ? "" : key_path + ": ") + problem),
        key_path_(key_path) {}
  const std::string& key_path() const noexcept { return key_path_; }

 private:
  std::string key_path_;
};

}  // namespace slamm::sim
