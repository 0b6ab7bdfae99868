// Checks an EXR's header and chunk table against the file itself and a memory budget
// before any reader (OpenImageIO, OpenEXRCore) allocates for it. A header may declare any
// data window; only the file can say whether the pixels are really there. Limits and
// messages: docs/reliability.md ("EXR header limits").
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace pf {

// The budget in bytes: the image_memory limit (core/limits.h; 16 GiB by default, raised with
// --limit image_memory=GIB or PASSFORGE_LIMIT_IMAGE_MEMORY), the decoded size (every
// channel as 32-bit float) of one part. Throws InputError naming the variable for a value
// that is not a positive number.
uint64_t maxImageMemoryBytes();

// What the check found, for tests and messages.
struct ExrHeaderSummary {
  int parts = 0;
  uint64_t chunks = 0;        // offset-table entries over all parts
  uint64_t decodedBytes = 0;  // the largest part, every channel as float
  uint64_t headerBytes = 0;   // magic, version and headers, up to the first offset table
  // A single-part scanline luminance/chroma image (Y, RY, BY, optionally A; RY and BY
  // sampled 2x2), as Imf::RgbaOutputFile writes with WRITE_YC: read through RgbaInputFile.
  bool luminanceChroma = false;
  std::string luminanceChromaLayer;  // its channels' layer prefix with the dot, "" for bare
};

// Reads the header(s) and offset tables of the EXR at `path` and throws RuntimeError naming
// the file (and the part, data window and limit) when: it is not an EXR of version 2; an
// attribute runs past the end of the file; a part is deep or has a subsampled channel
// other than in a single-part scanline luminance/chroma image; a data window is empty, inverted or
// wider than 2^31; the chunk count does not match the data window (or the part's chunkCount
// attribute); an offset-table entry points outside the file or at a chunk of another part or row,
// or a chunk runs past the end of the file; or a part's decoded size exceeds `maxImageBytes`.
ExrHeaderSummary checkExrFile(const std::string& path, uint64_t maxImageBytes);

// The same over bytes in memory; `name` stands for the file in messages (for fuzzing).
ExrHeaderSummary checkExrBytes(const std::string& name, const uint8_t* data, size_t size,
                               uint64_t maxImageBytes);

}  // namespace pf
