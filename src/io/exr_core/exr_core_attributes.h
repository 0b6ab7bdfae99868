// Puts an ExrStripSpec's metadata into an OpenEXRCore header, as OIIO's EXR writer would:
// the reader gives attributes OIIO's names and printed values (exr_reader.h), so both are
// mapped back to EXR names and typed EXR attributes here.
#pragma once

#include <openexr.h>

#include <map>
#include <string>

#include "io/exr_reader.h"
#include "io/image_types.h"

namespace pf {

// The EXR name of an attribute OIIO renamed on read ("Copyright" -> "owner",
// "openexr:dwaCompressionLevel" -> "dwaCompressionLevel"); other names unchanged. Empty for
// other "prefix:" names, whose fate only OIIO's writer knows (they make the caller use it).
std::string exrAttributeNameFor(const std::string& oiioName);

// Sets every attribute on part `part`. Returns false, naming the first attribute in
// `unsupported`, when one has a type this mapping does not know; the caller then writes
// through OIIO instead, so nothing is lost.
bool setCoreAttributes(exr_context_t context, int part, const ImageMetadata& metadata,
                       const std::map<std::string, AttributeText>& other, std::string& unsupported);

// The longest EXR name setCoreAttributes would write (after exrAttributeNameFor), in bytes:
// over 31 needs the long-names flag (exr_set_longname_support) before any attribute is set.
size_t longestCoreAttributeName(const ImageMetadata& metadata,
                                const std::map<std::string, AttributeText>& other);

// The same check without a context: whether setCoreAttributes would succeed.
bool coreAttributesSupported(const ImageMetadata& metadata,
                             const std::map<std::string, AttributeText>& other,
                             std::string& unsupported);

}  // namespace pf
