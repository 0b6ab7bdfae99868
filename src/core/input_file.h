// Input files read whole (scenes, recipes, thresholds): only regular files, only up to a
// stated size, checked before a byte is read. A device or FIFO (`--recipe /dev/zero`)
// would be read forever; a file past the limit would need more memory than it is worth.
#pragma once

#include <cstdint>
#include <string>

namespace pf {

// Scene files (JSON): 256 MiB. A 200 000-instance one-line scene is 18 MiB.
inline constexpr uintmax_t kMaxSceneFileBytes = uintmax_t(256) << 20;
// Recipes and diff thresholds: 16 MiB (real ones are a few KiB).
inline constexpr uintmax_t kMaxSmallJsonFileBytes = uintmax_t(16) << 20;

// InputError "PATH: cannot read the WHAT: ..." unless `path` is (or links to) a regular
// file of at most `maxBytes`: it names a missing file, a directory, a device, a FIFO or
// a socket, and the size against the limit.
void checkInputFile(const std::string& path, const std::string& what, uintmax_t maxBytes);

// checkInputFile, then the whole file. The checks are made on the opened file (opened
// without blocking, so a FIFO cannot stall it), so the file cannot be swapped in between.
std::string readInputFile(const std::string& path, const std::string& what, uintmax_t maxBytes);

}  // namespace pf
