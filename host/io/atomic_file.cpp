#include "host/io/atomic_file.h"

#include <fstream>
#include <system_error>

#include "host/core/input_error.h"

namespace slamm::io {

void write_text_atomic(const std::filesystem::path& path, std::string_view text) {
  auto temporary = path;
  temporary += ".partial";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "cannot open for writing");
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) throw InputError(path, "write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw InputError(path, "cannot move the written file into place");
  }
}

}  // namespace slamm::io
