// Scanlines per OpenEXR chunk for a compression: strips that are multiples of it never
// make the reader decode a chunk twice.
#pragma once

#include <string>

namespace pf {

inline int chunkRows(const std::string& compression) {
  const std::string base = compression.substr(0, compression.find(':'));
  if (base == "zip" || base == "pxr24") return 16;
  if (base == "piz" || base == "b44" || base == "b44a" || base == "dwaa") return 32;
  if (base == "dwab") return 256;
  return 1;  // none, rle, zips
}

}  // namespace pf
