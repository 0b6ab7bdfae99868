// OpenImageIO attributes -> ImageMetadata, shared by both EXR header readers.
#include "io/exr_metadata_params.h"

#include <algorithm>
#include <cstring>

namespace pf {
namespace {

// Older OIIO versions renamed these EXR attributes on read; report the EXR names.
std::string exrAttributeName(const std::string& oiioName) {
  if (oiioName == "worldtocamera") return "worldToCamera";
  if (oiioName == "worldtoscreen") return "worldToNDC";
  return oiioName;
}

// "oiio:*" attributes are synthesized by OIIO; compression has its own PartInfo field.
bool isHeaderAttribute(const std::string& name) {
  return name.rfind("oiio:", 0) != 0 && name != "compression";
}

}  // namespace

ImageMetadata metadataFromParams(const OIIO::ParamValueList& params,
                                 std::map<std::string, AttributeText>& other) {
  ImageMetadata meta;
  for (const OIIO::ParamValue& param : params) {
    std::string name = exrAttributeName(param.name().string());
    if (!isHeaderAttribute(name)) continue;
    const OIIO::TypeDesc type = param.type();
    if (type == OIIO::TypeString) {
      meta.strings[name] = param.get_string();
    } else if (type == OIIO::TypeInt) {
      meta.ints[name] = param.get_int();
    } else if (type == OIIO::TypeFloat) {
      meta.floats[name] = param.get_float();
    } else if (type == OIIO::TypeRational) {
      const int* v = static_cast<const int*>(param.data());
      meta.rationals[name] = {v[0], v[1]};
    } else if (type == OIIO::TypeMatrix44) {
      Mat4 m;
      std::memcpy(m.getValue(), param.data(), sizeof(float) * 16);
      meta.matrices[name] = m;
    } else {
      AttributeValue exact{type.basetype, type.aggregate, type.vecsemantics, type.arraylen, {}, {}};
      if (type.basetype == OIIO::TypeDesc::STRING) {
        for (int i = 0; i < std::max(1, type.arraylen); ++i)
          exact.strings.emplace_back(static_cast<const OIIO::ustring*>(param.data())[i].string());
      } else {
        auto first = static_cast<const unsigned char*>(param.data());
        exact.bytes.assign(first, first + type.size() * size_t(param.nvalues()));
      }
      other[name] = AttributeText{type.c_str(), param.get_string(), std::move(exact)};
    }
  }
  return meta;
}

}  // namespace pf
