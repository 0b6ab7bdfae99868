// Whether an EXR on disk reads back whole: for skipping frames a previous run finished.
#pragma once

#include <string>

namespace pf {

// True when `path` opens as an EXR and every channel of every part reads over its whole
// data window. A missing, truncated or damaged file gives false.
bool exrReadsBackComplete(const std::string& path);

}  // namespace pf
