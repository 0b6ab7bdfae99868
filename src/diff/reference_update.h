// `passforge diff --update`: accept the new render as the reference.
#pragma once

#include <string>

#include "diff/diff_result.h"

namespace pf {

// Whether `--update` has anything to copy: the reference is missing, or the diff found
// any difference at all (a layer not bit-identical, layout, listed metadata). Files
// whose pixels and listed metadata agree are left alone, so references do not churn.
bool referenceNeedsUpdate(const DiffResult& r, bool referenceExists);

// Reads every channel of every layer of `path` to the last row, so a truncated or
// corrupt file is found before it becomes a reference. RuntimeError naming the file.
void checkWholeExr(const std::string& path);

// Copies `newPath` over `referencePath` through a temporary file in the reference's
// directory and a rename, so a reference is never half-written. RuntimeError on failure.
void copyOverReference(const std::string& newPath, const std::string& referencePath);

}  // namespace pf
