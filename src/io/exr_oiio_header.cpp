// EXR part headers from OpenImageIO's ImageSpec.
#include "io/exr_oiio_header.h"

#include <fmt/core.h>

#include <algorithm>

#include "core/error.h"
#include "io/exr_metadata_params.h"

namespace pf {
namespace {

// A string attribute as ImageSpec::get_string_attribute finds it (any case, strings only).
std::string stringAttribute(const OIIO::ParamValueList& attributes, const char* name) {
  return attributes.get_string(name, "", /*casesensitive=*/false, /*convert=*/false);
}

}  // namespace

std::vector<ExrPartHeader> readOiioHeader(oiio::ImageReader& in, const std::string& path) {
  std::vector<ExrPartHeader> parts;
  const int expected = in.subimageCount();
  for (int s = 0; s < expected; ++s) {
    oiio::ImageLayout spec;
    if (!in.seek(s, spec))
      throw RuntimeError(fmt::format("cannot read part {} of EXR '{}': {}", s, path, in.error()));
    ExrPartHeader part;
    part.deep = spec.deep;
    part.info.name = stringAttribute(spec.attributes, "name");
    part.info.view = stringAttribute(spec.attributes, "view");
    part.info.compression = stringAttribute(spec.attributes, "compression");
    part.info.dataWindow = Box2i::fromOriginSize(spec.x, spec.y, spec.width, spec.height);
    part.info.displayWindow =
        Box2i::fromOriginSize(spec.fullX, spec.fullY, spec.fullWidth, spec.fullHeight);
    part.info.tiled = spec.tileWidth > 0;
    part.info.metadata = metadataFromParams(spec.attributes, part.info.otherAttributes);
    part.tileHeight = spec.tileWidth > 0 ? spec.tileHeight : 0;
    for (int c = 0; c < int(spec.channelNames.size()); ++c) {
      part.channelNames.push_back(spec.channelNames[c]);
      // Non-float EXR types (uint ids) are read as float like everything else.
      part.channelTypes.push_back(spec.channelFormat(c) == OIIO::TypeHalf ? PixelType::Half
                                                                          : PixelType::Float);
    }
    parts.push_back(std::move(part));
  }
  return parts;
}

}  // namespace pf
