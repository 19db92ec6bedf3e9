// Outputs written under a temporary name beside their final one and renamed into place, so
// that a crash or a failed write never leaves a partial file that looks complete.
#pragma once

#include <filesystem>
#include <functional>
#include <string_view>

namespace slamm::io {

// Calls write(temporary) - temporary is a hidden sibling of `path` with the same extension, so
// encoders that look at it still work - then renames it to `path`. On any failure the
// temporary is removed and an InputError naming `path` is thrown.
void write_atomic(const std::filesystem::path& path,
                  const std::function<void(const std::filesystem::path& temporary)>& write);

void write_text_atomic(const std::filesystem::path& path, std::string_view text);

}  // namespace slamm::io
