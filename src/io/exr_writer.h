// Multilayer / multi-part OpenEXR output through OpenImageIO.
#pragma once

#include <string>

#include "io/image_types.h"

namespace pf {

class ExrFile;

// How an EXR is written: the scene's `outputs` (compression, multipart) carry one of these to
// the writer as it is, and merge reads it back from the tiles (writeOptionsOf), so a new
// option is its field here, its use and read-back in exr_writer.cpp, its key in the scene
// parser and its row in docs/scene-format.md.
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

// The options `file` was written with, as far as its header tells: its first part's
// compression, and multipart when it has several parts (what merge writes a frame with).
ExrWriteOptions writeOptionsOf(const ExrFile& file);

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
