// Input files read whole (scenes, recipes, thresholds): only regular files, only up to a
// stated size, checked before a byte is read. A device or FIFO (`--recipe /dev/zero`)
// would be read forever; a file past the limit would need more memory than it is worth.
#pragma once

#include <cstdint>
#include <string>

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

}  // namespace pf
