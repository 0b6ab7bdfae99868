// Input files read whole (scenes, recipes, thresholds): only regular files, only up to a
// stated size, checked before a byte is read. A device or FIFO (`--recipe /dev/zero`)
// would be read forever; a file past the limit would need more memory than it is worth.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/limits.h"

namespace pf {

// InputError "PATH: cannot read the WHAT: ..." unless `path` is (or links to) a regular
// file of at most `maxBytes`: it names a missing file, a directory, a device, a FIFO or
// a socket, and the size against the limit.
void checkInputFile(const std::string& path, const std::string& what, uintmax_t maxBytes);
// The same with the size limit in force for `limit` (Limit::SceneFile: scene files, 256 MiB
// by default; Limit::TextFile: recipes and thresholds, 16 MiB), its message saying how to
// raise it.
void checkInputFile(const std::string& path, const std::string& what, Limit limit);

// checkInputFile, then the whole file. The checks are made on the opened file (opened
// without blocking, so a FIFO cannot stall it), so the file cannot be swapped in between.
std::string readInputFile(const std::string& path, const std::string& what, uintmax_t maxBytes);
std::string readInputFile(const std::string& path, const std::string& what, Limit limit);

// A whole input file mapped read-only, checked as readInputFile checks it: no copy, and no
// zero-filled buffer to fault in (on a VM, faulting in 37 MB of fresh memory costs 0.1 s;
// mapping the cached file, 0.02 s). The text is valid while the object lives. A file that
// another process truncates meanwhile would fault past its new end: inputs are not
// expected to change while passforge reads them.
class MappedInputFile {
 public:
  MappedInputFile(const std::string& path, const std::string& what, Limit limit);
  ~MappedInputFile();
  MappedInputFile(const MappedInputFile&) = delete;
  MappedInputFile& operator=(const MappedInputFile&) = delete;

  std::string_view text() const { return {static_cast<const char*>(data_), size_}; }

 private:
  void* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace pf
