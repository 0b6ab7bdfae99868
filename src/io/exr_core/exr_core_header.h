// EXR part headers from OpenEXRCore, exactly as OpenImageIO 2.4's EXR reader puts them in
// an ImageSpec (exr_oiio_header.h), so that opening an EXR does not need libOpenImageIO.
#pragma once

#include <openexr.h>

#include <string>
#include <vector>

#include "io/exr_part_header.h"

namespace pf {

// Every part of the file `context` has read: names, windows, compression, channels in OIIO's
// order, and attributes with OIIO's names, types and values. Returns false with `why` when a
// part has something OIIO's reader rejects or treats in a way not reproduced here (no
// channels, a subsampled channel, an empty string or float vector); the caller then asks
// OpenImageIO, which reports or reads it.
bool readCoreHeader(exr_const_context_t context, std::vector<ExrPartHeader>& parts,
                    std::string& why);

}  // namespace pf
