// SIGINT and SIGTERM (Ctrl-C, Slurm's scancel, a farm's pre-emption): the hidden temporary
// files of outputs being written are removed, the destinations stay as they were, and the
// process exits 130 (SIGINT) or 143 (SIGTERM).
//
// How: a fixed table of preallocated path buffers, one per temporary file being written.
// The handler only reads that table, calls unlink(2) on each live entry, write(2)s one line
// to stderr and _exit(2)s: all async-signal-safe, no allocation, no locks. Polling a flag
// from the render loop instead would leave a file being written by OpenImageIO (seconds
// for a large EXR) to finish first, and every loop that may run long to poll it.
#pragma once

#include <string>

namespace pf {

// Installs the handlers (once; later calls do nothing). A signal that was ignored when the
// process started (nohup, a background job of a script) stays ignored.
void installInterruptCleanup();

// Registers a temporary file for removal on SIGINT/SIGTERM; returns its slot. Call it
// before the file is created. RuntimeError when the path is longer than PATH_MAX or more
// than kMaxTempFiles are registered at once.
int registerTempFile(const std::string& path);
// The file was renamed into place or removed: forget it.
void unregisterTempFile(int slot);

inline constexpr int kMaxTempFiles = 64;

// What the handler does, without exiting: removes every registered file; returns how many
// unlink calls succeeded. Async-signal-safe.
int removeRegisteredTempFiles();

}  // namespace pf
