// An AttributeText as an OIIO ParamValue, exact where the value is known.
#include "io/attribute_value.h"

#include <vector>

namespace pf {

OIIO::ParamValue toParamValue(const std::string& name, const AttributeText& attribute) {
  if (!attribute.exact)
    return OIIO::ParamValue(name, OIIO::TypeDesc(attribute.type), attribute.value);
  const AttributeValue& v = *attribute.exact;
  const OIIO::TypeDesc type(OIIO::TypeDesc::BASETYPE(v.baseType),
                            OIIO::TypeDesc::AGGREGATE(v.aggregate),
                            OIIO::TypeDesc::VECSEMANTICS(v.semantics), v.arrayLength);
  if (type.basetype == OIIO::TypeDesc::STRING) {
    std::vector<const char*> chars;  // ParamValue turns these into ustrings
    for (const std::string& s : v.strings) chars.push_back(s.c_str());
    if (chars.size() != size_t(std::max(1, type.arraylen)))
      return OIIO::ParamValue(name, OIIO::TypeDesc(attribute.type), attribute.value);
    return OIIO::ParamValue(name, type, 1, chars.data());
  }
  if (v.bytes.size() != type.size())
    return OIIO::ParamValue(name, OIIO::TypeDesc(attribute.type), attribute.value);
  return OIIO::ParamValue(name, type, 1, v.bytes.data());
}

}  // namespace pf
