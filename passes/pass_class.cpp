// Names of pass classes and pixel types as files and scenes spell them.
#include "passes/pass_class.h"

#include "core/enum_names.h"
#include "core/error.h"

namespace pf {

const char* toString(PixelType t) {
  return t == PixelType::Half ? "half" : "float";
}

namespace {

constexpr EnumName<PassClass> kPassClassNames[] = {{PassClass::Lighting, "lighting"},
                                                   {PassClass::LightGroup, "light_group"},
                                                   {PassClass::Utility, "utility"},
                                                   {PassClass::Data, "data"},
                                                   {PassClass::Beauty, "beauty"}};

}  // namespace

const char* toString(PassClass c) {
  return nameOf(kPassClassNames, c, "lighting");
}

PassClass passClassFromString(const std::string& s) {
  if (const std::optional<PassClass> c = valueNamed(kPassClassNames, s)) return *c;
  std::string expected;
  for (const std::string& name : allNames(kPassClassNames))
    expected += (expected.empty() ? "" : ", ") + name;
  throw InputError("unknown pass class '" + s + "' (expected one of " + expected + ")");
}

}  // namespace pf
