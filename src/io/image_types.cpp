// Names of pass classes and pixel types, and EXR channel names of a layer.
#include "io/image_types.h"

#include "core/error.h"

namespace pf {

const char* toString(PixelType t) {
  return t == PixelType::Half ? "half" : "float";
}

const char* toString(PassClass c) {
  switch (c) {
    case PassClass::Lighting:
      return "lighting";
    case PassClass::LightGroup:
      return "light_group";
    case PassClass::Utility:
      return "utility";
    case PassClass::Data:
      return "data";
    case PassClass::Beauty:
      return "beauty";
  }
  return "lighting";
}

PassClass passClassFromString(const std::string& s) {
  for (PassClass c : {PassClass::Lighting, PassClass::LightGroup, PassClass::Utility,
                      PassClass::Data, PassClass::Beauty})
    if (s == toString(c)) return c;
  throw InputError("unknown pass class '" + s +
                   "' (expected lighting, light_group, utility, data or beauty)");
}

std::string ImageLayer::exrChannelName(size_t c) const {
  if (passClass == PassClass::Beauty) return channels[c];
  return name + "." + channels[c];
}

}  // namespace pf
