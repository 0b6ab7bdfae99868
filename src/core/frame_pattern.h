// Frame numbers in file names, as artists type them: `shot.####.exr` (one # per digit),
// `shot.%04d.exr` (printf) and `shot.$F4.exr` (Houdini); and frame ranges `A-B[xS]`.
#pragma once

#include <string>
#include <vector>

namespace pf {

// Whether `path` holds a frame placeholder (in its file name or folders).
bool hasFramePattern(const std::string& path);

// `path` with every placeholder replaced by `frame`, zero-padded to the placeholder's
// width (negative frames keep their sign before the digits).
std::string expandFramePattern(const std::string& path, int frame);

// "1001", "1001-1048" or "1001-1048x2": the frames in order. Throws InputError naming
// `what` (e.g. "--frames") for anything else, an end before the start, a step below 1,
// or more than `maxFrames` frames.
std::vector<int> parseFrameRange(const std::string& text, const std::string& what,
                                 size_t maxFrames = 1000000);

}  // namespace pf
