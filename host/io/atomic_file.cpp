#include "host/io/atomic_file.h"

#include <fmt/format.h>

#include <fstream>
#include <system_error>

#include "host/core/input_error.h"

namespace slamm::io {

void write_atomic(const std::filesystem::path& path,
                  const std::function<void(const std::filesystem::path& temporary)>& write) {
  auto temporary = path;
  temporary.replace_filename(fmt::format(".{}.partial{}", path.stem().string(), path.extension().string()));
  std::error_code ec;
  try {
    write(temporary);
  } catch (...) {
    std::filesystem::remove(temporary, ec);
    throw;
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw InputError(path, "cannot move the written file into place");
  }
}

void write_text_atomic(const std::filesystem::path& path, std::string_view text) {
  write_atomic(path, [&](const std::filesystem::path& temporary) {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "cannot open for writing");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) throw InputError(path, "write failed (disk full?)");
  });
}

}  // namespace slamm::io
