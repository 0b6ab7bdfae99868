// Test seam of the EXR writer: lets a test fail a write half-way without globals.
#pragma once

#include <functional>
#include <string>

#include "io/exr_writer.h"

namespace pf::detail {

// Called after each part's pixels are in the temporary file, before the rename.
// An exception thrown here aborts the write like an I/O failure would.
using ExrPartWrittenHook = std::function<void(const std::string& tempPath, int partIndex)>;

// writeExr() with a hook; writeExr(path, image, options) passes an empty hook.
void writeExrAtomically(const std::string& path, const RenderImage& image,
                        const ExrWriteOptions& options, const ExrPartWrittenHook& afterPart);

}  // namespace pf::detail
