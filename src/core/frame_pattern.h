// Frame numbers in file names, as artists type them: `shot.####.exr` (one # per digit),
// `shot.%04d.exr` (printf) and `shot.$F4.exr` (Houdini); and frame ranges `A-B[xS]`.
#pragma once

#include <string>
#include <vector>

#include "core/limits.h"

namespace pf {

// Whether `path` holds a frame placeholder (in its file name or folders). Both functions
// throw InputError, stating the accepted forms, for a placeholder that cannot be meant as
// written: `%%04d` (printf's escaped '%' before one), widths of 0 or over 10 digits
// (`$F2147483648`, `%00d`, eleven #).
bool hasFramePattern(const std::string& path);

// `path` with every placeholder replaced by `frame`, zero-padded to the placeholder's
// width (negative frames keep their sign before the digits).
std::string expandFramePattern(const std::string& path, int frame);

// "1001", "1001-1048" or "1001-1048x2": the frames in order. Throws InputError naming
// `what` (e.g. "--frames") for anything else, an end before the start, a step below 1,
// or more than `maxFrames` frames.
std::vector<int> parseFrameRange(const std::string& text, const std::string& what,
                                 size_t maxFrames = kMaxFramesInRange);

}  // namespace pf
