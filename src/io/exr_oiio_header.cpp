// EXR part headers from OpenImageIO's ImageSpec.
#include "io/exr_oiio_header.h"

#include <fmt/core.h>

#include <algorithm>

#include "core/error.h"
#include "io/exr_metadata_params.h"

namespace pf {

std::vector<ExrPartHeader> readOiioHeader(OIIO::ImageInput& in, const std::string& path) {
  std::vector<ExrPartHeader> parts;
  const int expected = std::max(1, in.spec().get_int_attribute("oiio:subimages", 1));
  for (int s = 0; s < expected; ++s) {
    if (!in.seek_subimage(s, 0))
      throw RuntimeError(
          fmt::format("cannot read part {} of EXR '{}': {}", s, path, in.geterror()));
    const OIIO::ImageSpec& spec = in.spec();
    ExrPartHeader part;
    part.deep = spec.deep;
    part.info.name = spec.get_string_attribute("name");
    part.info.view = spec.get_string_attribute("view");
    part.info.compression = spec.get_string_attribute("compression");
    part.info.dataWindow = Box2i::fromOriginSize(spec.x, spec.y, spec.width, spec.height);
    part.info.displayWindow =
        Box2i::fromOriginSize(spec.full_x, spec.full_y, spec.full_width, spec.full_height);
    part.info.tiled = spec.tile_width > 0;
    part.info.metadata = metadataFromParams(spec.extra_attribs, part.info.otherAttributes);
    part.tileHeight = spec.tile_width > 0 ? spec.tile_height : 0;
    for (int c = 0; c < spec.nchannels; ++c) {
      part.channelNames.push_back(spec.channelnames[c]);
      // Non-float EXR types (uint ids) are read as float like everything else.
      part.channelTypes.push_back(spec.channelformat(c) == OIIO::TypeHalf ? PixelType::Half
                                                                          : PixelType::Float);
    }
    parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace pf
