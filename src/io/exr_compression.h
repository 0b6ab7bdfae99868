// The EXR compressions, one row each: OpenEXR's number for it, the name OIIO and OpenEXR's
// tools spell it with, and what the writer, the header readers and the strip planners need
// to know of it. The one place that lists them.
#pragma once

#include <limits>
#include <string_view>

namespace pf {

struct ExrCompression {
  int number;         // OpenEXR's (Imf::Compression and exr_compression_t agree): 0..9
  const char* name;   // as OIIO's "compression" attribute and --compression take it
  int linesPerChunk;  // scanlines per chunk of a scanline part
  bool lossy;         // pxr24 rounds float to 24 bits, b44 and dwa quantize
  int maxLevel;       // the strength OIIO takes as "name:level", 1..maxLevel; 0: none
};

inline constexpr int kAnyPositiveLevel = std::numeric_limits<int>::max();

// Every compression OpenEXR 3.1 offers, in the order messages list them.
inline constexpr ExrCompression kExrCompressions[] = {
    {0, "none", 1, false, 0},
    {1, "rle", 1, false, 0},
    {3, "zip", 16, false, 9},
    {2, "zips", 1, false, 9},
    {4, "piz", 32, false, 0},
    {5, "pxr24", 16, true, 0},
    {6, "b44", 32, true, 0},
    {7, "b44a", 32, true, 0},
    {8, "dwaa", 32, true, kAnyPositiveLevel},
    {9, "dwab", 256, true, kAnyPositiveLevel},
};

// The row named `name` (a bare name: "zip", not "zip:9"); nullptr for any other text.
constexpr const ExrCompression* exrCompressionNamed(std::string_view name) {
  for (const ExrCompression& c : kExrCompressions)
    if (name == c.name) return &c;
  return nullptr;
}

// The row of OpenEXR's number `number`; nullptr for a number OpenEXR 3.1 does not define.
constexpr const ExrCompression* exrCompressionNumbered(int number) {
  for (const ExrCompression& c : kExrCompressions)
    if (number == c.number) return &c;
  return nullptr;
}

// "dwaa:45" -> "dwaa"; a name without a level is returned whole.
constexpr std::string_view baseCompression(std::string_view compression) {
  return compression.substr(0, compression.find(':'));
}

// Scanlines per chunk of a scanline part compressed with `compression` ("zip", "dwaa:45"):
// strips of whole multiples never make the reader decode a chunk twice. 1 for a name that is
// none of the table's.
constexpr int chunkRows(std::string_view compression) {
  const ExrCompression* c = exrCompressionNamed(baseCompression(compression));
  return c ? c->linesPerChunk : 1;
}

}  // namespace pf
