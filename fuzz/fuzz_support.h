// What the fuzz targets share: a scratch file per process for readers that take a path,
// and the rule that only the documented error types may escape a reader.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <typeinfo>

#include "core/error.h"

namespace pf::fuzz {

// A per-process scratch directory on tmpfs when there is one, removed at exit.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path base =
        fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    fs::path d = base / ("passforge-fuzz-" + std::to_string(getpid()));
    fs::create_directories(d);
    static const std::string removeAtExit = d.string();
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(removeAtExit, ec);
    });
    return d;
  }();
  return dir;
}

inline std::string writeScratch(const std::string& name, const uint8_t* data, size_t size) {
  const std::string path = (scratchDir() / name).string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  return path;
}

// A reader may refuse its input only with the error its header documents; anything else
// (std::bad_alloc, a library's own exception, std::out_of_range...) reaches the user as a
// raw exit 1, so it is a finding: abort, and libFuzzer keeps the input.
[[noreturn]] inline void unexpected(const char* target, const std::exception& e) {
  std::fprintf(stderr, "%s: unexpected %s: %s\n", target, typeid(e).name(), e.what());
  std::abort();
}

}  // namespace pf::fuzz

// Runs `body`; InputError (and RuntimeError where `runtimeOk`) are the expected refusals.
#define PF_FUZZ_GUARD(target, runtimeOk, body)         \
  try {                                                \
    body;                                              \
  } catch (const pf::InputError&) {                    \
  } catch (const pf::RuntimeError& e) {                \
    if (!(runtimeOk)) pf::fuzz::unexpected(target, e); \
  } catch (const std::exception& e) {                  \
    pf::fuzz::unexpected(target, e);                   \
  }
