// Puts EXR header attributes into an OpenEXRCore header as OIIO's writer would.
#include "io/exr_core/exr_core_attributes.h"

#include <OpenImageIO/paramlist.h>
#include <openexr.h>

#include <algorithm>
#include <cstring>
#include <ctime>
#include <vector>

#include "io/attribute_value.h"

namespace pf {
namespace {

using OIIO::TypeDesc;

// Attributes the writer sets itself (windows, channels, compression) or that describe the
// old file (chunk count, version): never copied.
bool ownedByTheWriter(const std::string& exrName) {
  static const char* const kOwned[] = {"channels",   "compression", "dataWindow", "displayWindow",
                                       "chunkCount", "version",     "type",       "tiles",
                                       "name",       "lineOrder"};
  for (const char* owned : kOwned)
    if (exrName == owned) return true;
  return false;
}

// Writes one typed value (context null: only checks that it could).
bool setParam(exr_context_t context, int part, const char* name, const OIIO::ParamValue& value) {
  const TypeDesc t = value.type();
  const void* data = value.data();
  auto floats = static_cast<const float*>(data);
  auto doubles = static_cast<const double*>(data);
  auto ints = static_cast<const int32_t*>(data);
  auto ok = [](exr_result_t r) { return r == EXR_ERR_SUCCESS; };
  const bool check = context == nullptr;

  if (t.basetype == TypeDesc::STRING && t.aggregate == TypeDesc::SCALAR) {
    auto strings = static_cast<const char* const*>(data);
    if (t.arraylen == 0) return check || ok(exr_attr_set_string(context, part, name, strings[0]));
    std::vector<const char*> list(strings, strings + t.arraylen);
    return check ||
           ok(exr_attr_set_string_vector(context, part, name, int32_t(list.size()), list.data()));
  }
  if (t.vecsemantics == TypeDesc::TIMECODE && t.basetype == TypeDesc::UINT && t.arraylen == 2) {
    exr_attr_timecode_t tc;
    std::memcpy(&tc.time_and_flags, data, 4);
    std::memcpy(&tc.user_data, static_cast<const char*>(data) + 4, 4);
    return check || ok(exr_attr_set_timecode(context, part, name, &tc));
  }
  if (t.vecsemantics == TypeDesc::KEYCODE && t.basetype == TypeDesc::INT && t.arraylen == 7) {
    const exr_attr_keycode_t kc{ints[0], ints[1], ints[2], ints[3], ints[4], ints[5], ints[6]};
    return check || ok(exr_attr_set_keycode(context, part, name, &kc));
  }
  if (t.vecsemantics == TypeDesc::BOX && t.aggregate == TypeDesc::VEC2 && t.arraylen == 2) {
    if (t.basetype == TypeDesc::INT) {
      const exr_attr_box2i_t box{{{ints[0], ints[1]}}, {{ints[2], ints[3]}}};
      return check || ok(exr_attr_set_box2i(context, part, name, &box));
    }
    if (t.basetype == TypeDesc::FLOAT) {
      const exr_attr_box2f_t box{{{floats[0], floats[1]}}, {{floats[2], floats[3]}}};
      return check || ok(exr_attr_set_box2f(context, part, name, &box));
    }
    return false;
  }
  if (t.vecsemantics == TypeDesc::RATIONAL && t.basetype == TypeDesc::INT &&
      t.aggregate == TypeDesc::VEC2 && t.arraylen == 0) {
    const exr_attr_rational_t r{ints[0], uint32_t(ints[1])};
    return check || ok(exr_attr_set_rational(context, part, name, &r));
  }
  if (t.basetype == TypeDesc::FLOAT && t.aggregate == TypeDesc::SCALAR && t.arraylen > 0) {
    if (std::strcmp(name, "chromaticities") == 0 && t.arraylen == 8) {
      const exr_attr_chromaticities_t c{floats[0], floats[1], floats[2], floats[3],
                                        floats[4], floats[5], floats[6], floats[7]};
      return check || ok(exr_attr_set_chromaticities(context, part, name, &c));
    }
    return check || ok(exr_attr_set_float_vector(context, part, name, t.arraylen, floats));
  }
  if (t.arraylen != 0) return false;

  switch (t.basetype) {
    case TypeDesc::INT:
      if (t.aggregate == TypeDesc::SCALAR)
        return check || ok(exr_attr_set_int(context, part, name, ints[0]));
      if (t.aggregate == TypeDesc::VEC2) {
        const exr_attr_v2i_t v{{{ints[0], ints[1]}}};
        return check || ok(exr_attr_set_v2i(context, part, name, &v));
      }
      if (t.aggregate == TypeDesc::VEC3) {
        const exr_attr_v3i_t v{{{ints[0], ints[1], ints[2]}}};
        return check || ok(exr_attr_set_v3i(context, part, name, &v));
      }
      return false;
    case TypeDesc::FLOAT:
      switch (t.aggregate) {
        case TypeDesc::SCALAR:
          return check || ok(exr_attr_set_float(context, part, name, floats[0]));
        case TypeDesc::VEC2: {
          const exr_attr_v2f_t v{{{floats[0], floats[1]}}};
          return check || ok(exr_attr_set_v2f(context, part, name, &v));
        }
        case TypeDesc::VEC3: {
          const exr_attr_v3f_t v{{{floats[0], floats[1], floats[2]}}};
          return check || ok(exr_attr_set_v3f(context, part, name, &v));
        }
        case TypeDesc::MATRIX33: {
          exr_attr_m33f_t m;
          std::memcpy(m.m, floats, sizeof m.m);
          return check || ok(exr_attr_set_m33f(context, part, name, &m));
        }
        case TypeDesc::MATRIX44: {
          exr_attr_m44f_t m;
          std::memcpy(m.m, floats, sizeof m.m);
          return check || ok(exr_attr_set_m44f(context, part, name, &m));
        }
        default:
          return false;
      }
    case TypeDesc::DOUBLE:
      switch (t.aggregate) {
        case TypeDesc::SCALAR:
          return check || ok(exr_attr_set_double(context, part, name, doubles[0]));
        case TypeDesc::VEC2: {
          const exr_attr_v2d_t v{{{doubles[0], doubles[1]}}};
          return check || ok(exr_attr_set_v2d(context, part, name, &v));
        }
        case TypeDesc::VEC3: {
          const exr_attr_v3d_t v{{{doubles[0], doubles[1], doubles[2]}}};
          return check || ok(exr_attr_set_v3d(context, part, name, &v));
        }
        case TypeDesc::MATRIX33: {
          exr_attr_m33d_t m;
          std::memcpy(m.m, doubles, sizeof m.m);
          return check || ok(exr_attr_set_m33d(context, part, name, &m));
        }
        case TypeDesc::MATRIX44: {
          exr_attr_m44d_t m;
          std::memcpy(m.m, doubles, sizeof m.m);
          return check || ok(exr_attr_set_m44d(context, part, name, &m));
        }
        default:
          return false;
      }
    default:
      return false;
  }
}

// "YYYY:MM:DD HH:MM:SS", local time: EXR's capDate format.
std::string nowAsExifDate() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y:%m:%d %H:%M:%S", &local);
  return text;
}

bool setAll(exr_context_t context, int part, const ImageMetadata& metadata,
            const std::map<std::string, AttributeText>& other, std::string& unsupported) {
  // Returns false when `oiioName` cannot be written; true when written or deliberately skipped.
  auto put = [&](const std::string& oiioName, const OIIO::ParamValue& value) {
    const std::string name = exrAttributeNameFor(oiioName);
    if (!name.empty() && ownedByTheWriter(name)) return true;
    if (!name.empty() && setParam(context, part, name.c_str(), value)) return true;
    unsupported = oiioName;
    return false;
  };
  for (const auto& [name, attribute] : other)
    if (!put(name, toParamValue(name, attribute))) return false;
  for (const auto& [name, value] : metadata.strings) {
    // The line order is the writer's (increasing); any other order goes through OIIO.
    if (name == "openexr:lineOrder" || name == "lineOrder") {
      if (value == "increasingY") continue;
      unsupported = name;
      return false;
    }
    if (!put(name, OIIO::ParamValue(name, value))) return false;
  }
  for (const auto& [name, value] : metadata.ints)
    if (!put(name, OIIO::ParamValue(name, value))) return false;
  for (const auto& [name, value] : metadata.floats)
    if (!put(name, OIIO::ParamValue(name, value))) return false;
  for (const auto& [name, value] : metadata.matrices)
    if (!put(name, OIIO::ParamValue(name, OIIO::TypeMatrix44, 1, value.getValue()))) return false;
  for (const auto& [name, value] : metadata.rationals)
    if (!put(name, OIIO::ParamValue(name, OIIO::TypeRational, 1, value.data()))) return false;
  // OIIO's writer stamps files that have no date with the time of writing; so does this.
  if (!metadata.strings.count("DateTime") && !metadata.strings.count("capDate"))
    return put("DateTime", OIIO::ParamValue("DateTime", nowAsExifDate()));
  return true;
}

}  // namespace

std::string exrAttributeNameFor(const std::string& oiioName) {
  static const std::map<std::string, std::string> kRenamed = {
      {"worldtocamera", "worldToCamera"},
      {"worldtoscreen", "worldToNDC"},
      {"DateTime", "capDate"},
      {"ImageDescription", "comments"},
      {"Copyright", "owner"},
      {"PixelAspectRatio", "pixelAspectRatio"},
      {"XResolution", "xDensity"},
      {"ExposureTime", "expTime"},
      {"FNumber", "aperture"},
      {"smpte:TimeCode", "timeCode"},
      {"smpte:KeyCode", "keyCode"},
      {"FramesPerSecond", "framesPerSecond"},
  };
  if (auto it = kRenamed.find(oiioName); it != kRenamed.end()) return it->second;
  const std::string openexrPrefix = "openexr:";
  if (oiioName.rfind(openexrPrefix, 0) == 0) return oiioName.substr(openexrPrefix.size());
  // "tiff:", "exif:"...: OIIO's writer decides which of these it keeps; leave them to it.
  if (oiioName.find(':') != std::string::npos) return "";
  return oiioName;
}

bool setCoreAttributes(exr_context_t context, int part, const ImageMetadata& metadata,
                       const std::map<std::string, AttributeText>& other,
                       std::string& unsupported) {
  return context && setAll(context, part, metadata, other, unsupported);
}

size_t longestCoreAttributeName(const ImageMetadata& metadata,
                                const std::map<std::string, AttributeText>& other) {
  size_t longest = 0;
  auto see = [&](const std::string& oiioName) {
    longest = std::max(longest, exrAttributeNameFor(oiioName).size());
  };
  for (const auto& entry : other) see(entry.first);
  for (const auto& entry : metadata.strings) see(entry.first);
  for (const auto& entry : metadata.ints) see(entry.first);
  for (const auto& entry : metadata.floats) see(entry.first);
  for (const auto& entry : metadata.matrices) see(entry.first);
  for (const auto& entry : metadata.rationals) see(entry.first);
  return longest;
}

bool coreAttributesSupported(const ImageMetadata& metadata,
                             const std::map<std::string, AttributeText>& other,
                             std::string& unsupported) {
  return setAll(nullptr, 0, metadata, other, unsupported);
}

}  // namespace pf
