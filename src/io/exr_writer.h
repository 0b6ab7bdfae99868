// Multilayer / multi-part OpenEXR output through OpenImageIO.
#pragma once

#include <string>

#include "io/image_types.h"

namespace pf {

struct ExrWriteOptions {
  // none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa, dwab, optionally ":<level>" (zip:9,
  // dwaa:45). Lossy ones apply to colour passes only: data passes then get a zip part.
  std::string compression = "zip";
  bool multipart = false;  // one named part per pass (beauty's is "rgba")
};

// Validates the compression name, then writes `path` atomically: a temporary
// file in the same directory, renamed over the destination only when complete.
// Throws InputError for bad options, RuntimeError for I/O failures.
void writeExr(const std::string& path, const RenderImage& image, const ExrWriteOptions& options);

// Checks an EXR destination before the work that fills it: the name ends in .exr (any
// case; another extension would put EXR data under a name readers take for something
// else), and it is not an existing FIFO, device or directory (checkOutputPath).
// `what` names it in the message ("the EXR output", "--diff-exr"), `hint` follows in
// parentheses. Throws InputError.
void checkExrOutputPath(const std::string& path, const std::string& what,
                        const std::string& hint = "");

// dwaa, dwab, pxr24, b44, b44a (with or without a level).
bool isLossyCompression(const std::string& compression);

// The checks writeExr makes on its options, for callers that want to fail
// before hours of rendering rather than after. Throws InputError.
void validateExrWriteOptions(const ExrWriteOptions& options);

}  // namespace pf
