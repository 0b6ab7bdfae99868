// An AttributeText as an OIIO ParamValue, for the EXR writers: from its exact value when
// the reader recorded one, else parsed from its text (attributes built by hand).
#pragma once

#include <OpenImageIO/paramlist.h>

#include <string>

#include "io/exr_reader.h"

namespace pf {

OIIO::ParamValue toParamValue(const std::string& name, const AttributeText& attribute);

}  // namespace pf
