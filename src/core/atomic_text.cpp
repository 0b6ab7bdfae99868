// Writes text to a temporary file beside the target, then renames it.
#include "core/atomic_text.h"

#include <fmt/core.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/atomic_output.h"
#include "core/error.h"

namespace pf {

namespace fs = std::filesystem;

void writeTextAtomically(const std::string& path, const std::string& text) {
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  AtomicOutput output(path);
  {
    std::ofstream out(output.tempPath(), std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out) {
      const int error = errno;
      output.discard();
      throw RuntimeError(fmt::format("cannot write '{}': {}", path, std::strerror(error)));
    }
  }
  output.commit();
}

}  // namespace pf
