// OpenImageIO's attribute list of one EXR part as passforge's ImageMetadata: the one
// conversion both header readers (OIIO's ImageSpec, OpenEXRCore) go through, so they agree.
// Needs libOpenImageIO_Util only (ParamValue, TypeDesc), not libOpenImageIO.
#pragma once

#include <OpenImageIO/paramlist.h>

#include <map>
#include <string>

#include "io/exr_reader.h"
#include "io/image_types.h"

namespace pf {

// Strings, ints, floats, rationals and 4x4 float matrices go to their slots; any other type
// to `other`, with its exact value. "oiio:*" attributes (OIIO's own) and "compression"
// (PartInfo::compression) are left out.
ImageMetadata metadataFromParams(const OIIO::ParamValueList& params,
                                 std::map<std::string, AttributeText>& other);

}  // namespace pf
