// What ExrFile knows of one part before reading pixels, whichever library parsed the header:
// OpenImageIO (exr_oiio_header.h) or OpenEXRCore (exr_core/exr_core_header.h). Both give
// attributes OpenImageIO's names, types and printed values, and channels in its order.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/exr_reader.h"
#include "io/image_types.h"

namespace pf {

struct ExrPartHeader {
  PartInfo info;
  // In OpenImageIO's order (within a layer R, G, B, A first, not the file's alphabetical
  // order): ChannelInfo::indexInPart indexes these, and OIIO's pixel reads count the same way.
  std::vector<std::string> channelNames;
  std::vector<PixelType> channelTypes;  // uint channels are read as float
  int tileHeight = 0;                   // 0 = scanline part
  bool deep = false;
};

}  // namespace pf
