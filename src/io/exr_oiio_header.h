// The parts of an EXR as OpenImageIO's ImageSpec describes them: the reference the
// OpenEXRCore header reader (exr_core/exr_core_header.h) matches, and the path ExrFile takes
// when OpenEXRCore cannot parse a header.
#pragma once

#include <string>
#include <vector>

#include "io/exr_part_header.h"
#include "io/oiio_module/oiio_library.h"

namespace pf {

// Every part of the file `in` has open (`path` names it in errors). Throws RuntimeError
// naming the file when OIIO cannot seek to a part.
std::vector<ExrPartHeader> readOiioHeader(oiio::ImageReader& in, const std::string& path);

}  // namespace pf
