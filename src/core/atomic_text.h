// Text outputs (reports, job files) written to a temporary file beside the target, then
// renamed (AtomicOutput).
#pragma once

#include <string>

namespace pf {

// Creates the parent directory if needed. RuntimeError naming `path` on failure; the
// destination is never left half-written.
void writeTextAtomically(const std::string& path, const std::string& text);

}  // namespace pf
