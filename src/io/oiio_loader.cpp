// Finds and loads libpassforge_oiio.so once per process.
#include "io/oiio_loader.h"

#include <dlfcn.h>
#include <fmt/core.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include "core/error.h"

namespace pf {
namespace {

namespace fs = std::filesystem;

constexpr const char* kModuleName = "libpassforge_oiio.so";

// The directory of the executable or shared object this function was linked into (the
// passforge tool, a test, the Python extension).
fs::path directoryOfThisCode() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&directoryOfThisCode), &info) == 0 || !info.dli_fname)
    return {};
  std::error_code ec;
  const fs::path self = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path() : self.parent_path();
}

std::vector<std::string> candidatePaths() {
  // An explicit file (a relocated install) is the only one tried.
  if (const char* file = std::getenv("PASSFORGE_OIIO_MODULE"); file && *file) return {file};
  std::vector<std::string> paths;
  if (const fs::path dir = directoryOfThisCode(); !dir.empty())
    paths.push_back((dir / kModuleName).string());
  paths.push_back(PASSFORGE_OIIO_MODULE_PATH);  // the build tree's
  return paths;
}

const oiio::Library& load() {
  std::string tried;
  for (const std::string& path : candidatePaths()) {
    std::error_code ec;
    if (!fs::exists(path, ec)) {
      tried += fmt::format("\n  {}: no such file", path);
      continue;
    }
    // Local: OpenImageIO's symbols stay out of the process's global scope.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      tried += fmt::format("\n  {}: {}", path, dlerror());
      continue;
    }
    using Entry = const oiio::Library* (*)(int);
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "passforge_oiio_library"));
    const oiio::Library* library = entry ? entry(oiio::kInterfaceVersion) : nullptr;
    if (!library) {
      tried += fmt::format("\n  {}: {}", path,
                           entry ? fmt::format("built for another version of passforge "
                                               "(interface {} expected)",
                                               oiio::kInterfaceVersion)
                                 : "not a passforge OpenImageIO module");
      dlclose(handle);
      continue;
    }
    return *library;  // never unloaded: OpenImageIO keeps threads and caches until exit
  }
  throw RuntimeError(
      fmt::format("cannot load passforge's OpenImageIO module ({}), needed for this file "
                  "format or operation; tried:{}",
                  kModuleName, tried));
}

}  // namespace

const oiio::Library& oiioLibrary() {
  // Once per process; a failed load is retried by the next call (and fails again the same
  // way), so every caller gets the error.
  static std::mutex mutex;
  static const oiio::Library* library = nullptr;
  std::lock_guard<std::mutex> lock(mutex);
  if (!library) library = &load();
  return *library;
}

}  // namespace pf
