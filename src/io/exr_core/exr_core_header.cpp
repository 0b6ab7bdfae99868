// OpenEXRCore header -> what OpenImageIO 2.4's EXR reader (OpenImageIO's exrinput.cpp, the
// Imf-based one 2.4 uses by default) puts in its ImageSpec. The rules below are checked
// against the installed OIIO by exr_core_header_test.cpp on every EXR the tests reach.
#include "io/exr_core/exr_core_header.h"

#include <OpenImageIO/paramlist.h>
#include <OpenImageIO/strutil.h>
#include <fmt/core.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <numeric>
#include <string_view>
#include <unordered_map>

#include "io/exr_compression.h"
#include "io/exr_metadata_params.h"

namespace pf {
namespace {

using OIIO::ParamValue;
using OIIO::TypeDesc;

// EXR attribute names OIIO renames; "" = never an attribute (ImageSpec fields, or read
// specially). Attribute types OIIO drops (preview, lineOrder, deepImageState, opaque) are
// dropped by toParam.
const std::map<std::string_view, std::string_view> kOiioNames = {
    {"cameraTransform", "worldtocamera"},
    {"capDate", "DateTime"},
    {"comments", "ImageDescription"},
    {"owner", "Copyright"},
    {"pixelAspectRatio", "PixelAspectRatio"},
    {"xDensity", "XResolution"},
    {"expTime", "ExposureTime"},
    {"aperture", "FNumber"},
    {"chunkCount", "openexr:chunkCount"},
    {"maxSamplesPerPixel", "openexr:maxSamplesPerPixel"},
    {"dwaCompressionLevel", "openexr:dwaCompressionLevel"},
    {"channels", ""},
    {"compression", ""},
    {"dataWindow", ""},
    {"displayWindow", ""},
    {"envmap", ""},
    {"tiledesc", ""},
    {"tiles", ""},
    {"openexr:lineOrder", ""},
    {"type", ""},
};

const char* compressionName(exr_compression_t compression) {
  const ExrCompression* known = exrCompressionNumbered(int(compression));
  return known ? known->name : nullptr;
}

// ImageSpec::attribute: a name already present in any case is replaced in place.
void setAttribute(OIIO::ParamValueList& list, ParamValue value) {
  list.add_or_replace(std::move(value), /*casesensitive=*/false);
}

template <typename T>
ParamValue param(std::string_view name, TypeDesc type, const T* value) {
  return ParamValue(name, type, 1, value);
}

// A 32-bit rational as OIIO keeps it: an int pair, divided by their common factor when the
// denominator does not fit an int; false when they have none (OIIO drops those).
bool rationalPair(const exr_attr_rational_t& r, int pair[2]) {
  if (r.denom < (1u << 31)) {
    pair[0] = r.num;
    pair[1] = int(r.denom);
    return true;
  }
  const int f = int(std::gcd(int64_t(r.num), int64_t(r.denom)));
  if (f <= 1) return false;
  pair[0] = r.num / f;
  pair[1] = int(r.denom / uint32_t(f));
  return true;
}

// One attribute as the ParamValue OIIO makes of it. False: OIIO drops it (`why` stays
// empty) or this reader declines the file (`why` set).
bool toParam(const exr_attribute_t& attr, std::string_view name, ParamValue& out,
             std::string& why) {
  const bool inPlace =
      attr.type == EXR_ATTR_INT || attr.type == EXR_ATTR_FLOAT || attr.type == EXR_ATTR_DOUBLE;
  if (!inPlace && !attr.rawptr) return false;  // Core gives every other value by pointer
  switch (attr.type) {
    case EXR_ATTR_STRING: {
      if (!attr.string || attr.string->length <= 0 || !attr.string->str) return false;
      // OIIO stores the value as a C string: up to the first NUL.
      const size_t n = strnlen(attr.string->str, size_t(attr.string->length));
      out = ParamValue(name, std::string_view(attr.string->str, n));
      return true;
    }
    case EXR_ATTR_STRING_VECTOR: {
      const exr_attr_string_vector_t* sv = attr.stringvector;
      if (!sv || sv->n_strings <= 0 || !sv->strings) {
        why = fmt::format("attribute '{}' is an empty string vector", name);
        return false;
      }
      std::vector<OIIO::ustring> strings;
      for (int32_t i = 0; i < sv->n_strings; ++i) {
        const exr_attr_string_t& s = sv->strings[i];
        strings.emplace_back(s.length > 0 && s.str ? std::string_view(s.str, size_t(s.length))
                                                   : std::string_view());
      }
      out = ParamValue(name, TypeDesc(TypeDesc::STRING, int(strings.size())), 1, strings.data());
      return true;
    }
    case EXR_ATTR_FLOAT_VECTOR: {
      const exr_attr_float_vector_t* fv = attr.floatvector;
      if (!fv || fv->length <= 0 || !fv->arr) {
        why = fmt::format("attribute '{}' is an empty float vector", name);
        return false;
      }
      out = param(name, TypeDesc(TypeDesc::FLOAT, fv->length), fv->arr);
      return true;
    }
    case EXR_ATTR_INT:
      out = ParamValue(name, attr.i);
      return true;
    case EXR_ATTR_FLOAT:
      out = ParamValue(name, attr.f);
      return true;
    case EXR_ATTR_DOUBLE:
      out = param(name, TypeDesc(TypeDesc::DOUBLE), &attr.d);
      return true;
    case EXR_ATTR_V2I:
      out = param(name, TypeDesc(TypeDesc::INT, TypeDesc::VEC2), attr.v2i->arr);
      return true;
    case EXR_ATTR_V2F:
      out = param(name, TypeDesc(TypeDesc::FLOAT, TypeDesc::VEC2), attr.v2f->arr);
      return true;
    case EXR_ATTR_V2D:
      out = param(name, TypeDesc(TypeDesc::DOUBLE, TypeDesc::VEC2), attr.v2d->arr);
      return true;
    case EXR_ATTR_V3I:
      out = param(name, TypeDesc(TypeDesc::INT, TypeDesc::VEC3, TypeDesc::VECTOR), attr.v3i->arr);
      return true;
    case EXR_ATTR_V3F:
      out = param(name, OIIO::TypeVector, attr.v3f->arr);
      return true;
    case EXR_ATTR_V3D:
      out =
          param(name, TypeDesc(TypeDesc::DOUBLE, TypeDesc::VEC3, TypeDesc::VECTOR), attr.v3d->arr);
      return true;
    case EXR_ATTR_M33F:
      out = param(name, OIIO::TypeMatrix33, attr.m33f->m);
      return true;
    case EXR_ATTR_M33D:
      out = param(name, TypeDesc(TypeDesc::DOUBLE, TypeDesc::MATRIX33), attr.m33d->m);
      return true;
    case EXR_ATTR_M44F:
      out = param(name, OIIO::TypeMatrix44, attr.m44f->m);
      return true;
    case EXR_ATTR_M44D:
      out = param(name, TypeDesc(TypeDesc::DOUBLE, TypeDesc::MATRIX44), attr.m44d->m);
      return true;
    case EXR_ATTR_BOX2I: {
      const int32_t v[4] = {attr.box2i->min.x, attr.box2i->min.y, attr.box2i->max.x,
                            attr.box2i->max.y};
      out = param(name, TypeDesc(TypeDesc::INT, TypeDesc::VEC2, 2), v);
      return true;
    }
    case EXR_ATTR_BOX2F: {
      const float v[4] = {attr.box2f->min.x, attr.box2f->min.y, attr.box2f->max.x,
                          attr.box2f->max.y};
      out = param(name, TypeDesc(TypeDesc::FLOAT, TypeDesc::VEC2, 2), v);
      return true;
    }
    case EXR_ATTR_CHROMATICITIES: {
      const exr_attr_chromaticities_t& c = *attr.chromaticities;
      const float v[8] = {c.red_x,  c.red_y,  c.green_x, c.green_y,
                          c.blue_x, c.blue_y, c.white_x, c.white_y};
      out = param(name, TypeDesc(TypeDesc::FLOAT, 8), v);
      return true;
    }
    case EXR_ATTR_TIMECODE: {
      const uint32_t v[2] = {attr.timecode->time_and_flags, attr.timecode->user_data};
      out = param(name == "timeCode" ? "smpte:TimeCode" : name, OIIO::TypeTimeCode, v);
      return true;
    }
    case EXR_ATTR_KEYCODE: {
      const exr_attr_keycode_t& k = *attr.keycode;
      const int32_t v[7] = {k.film_mfc_code, k.film_type,       k.prefix,         k.count,
                            k.perf_offset,   k.perfs_per_frame, k.perfs_per_count};
      out = param(name == "keyCode" ? "smpte:KeyCode" : name, OIIO::TypeKeyCode, v);
      return true;
    }
    case EXR_ATTR_RATIONAL: {
      int v[2];
      if (!rationalPair(*attr.rational, v)) return false;
      out = param(name, OIIO::TypeRational, v);
      return true;
    }
    default:  // preview, lineOrder, deepImageState, envmap, compression, chlist, tiledesc, opaque
      return false;
  }
}

// OIIO's order within a layer: R, G, B, A... first (OIIO's special-name list), then the
// rest by name; X, Y, Z come before the others in a layer that has X and Y or Z.
int specialIndex(std::string_view suffix, bool positionLayer) {
  static const char* const kUsual[] = {"R",    "Red",  "G",  "Green", "B",     "Blue", "Y",
                                       "real", "imag", "A",  "Alpha", "AR",    "RA",   "AG",
                                       "GA",   "AB",   "BA", "Z",     "Depth", "Zback"};
  static const char* const kPosition[] = {"R",  "Red", "G",    "Green", "B",  "Blue",  "X",
                                          "Y",  "Z",   "real", "imag",  "A",  "Alpha", "AR",
                                          "RA", "AG",  "GA",   "AB",    "BA", "Depth", "Zback"};
  auto find = [&](const auto& names) {
    for (size_t i = 0; i < std::size(names); ++i)
      if (OIIO::Strutil::iequals(suffix, names[i])) return int(i);
    return 10000;
  };
  return positionLayer ? find(kPosition) : find(kUsual);
}

struct SortedChannel {
  std::string_view name, layer, suffix;  // layer keeps its dot: "diffuse.", "" for bare channels
  int special = 10000;
  PixelType type = PixelType::Float;
};

// The channel list in OIIO's order. False when OIIO would refuse the part.
bool readChannels(const exr_attr_chlist_t& list, ExrPartHeader& part, std::string& why) {
  if (list.num_channels <= 0 || !list.entries) {
    why = "a part has no channels";
    return false;
  }
  std::vector<SortedChannel> channels(size_t(list.num_channels));
  for (size_t c = 0; c < channels.size(); ++c) {
    const exr_attr_chlist_entry_t& entry = list.entries[c];
    if (entry.x_sampling != 1 || entry.y_sampling != 1) {
      why = "a channel is subsampled";
      return false;
    }
    SortedChannel& ch = channels[c];
    // Views into Core's channel list, which lives as long as the context. OIIO takes the
    // name as a C string.
    if (entry.name.str && entry.name.length > 0)
      ch.name =
          std::string_view(entry.name.str, strnlen(entry.name.str, size_t(entry.name.length)));
    const size_t dot = ch.name.find_last_of('.');
    ch.layer = dot == std::string_view::npos ? std::string_view() : ch.name.substr(0, dot + 1);
    ch.suffix = dot == std::string_view::npos ? ch.name : ch.name.substr(dot + 1);
    ch.type = entry.pixel_type == EXR_PIXEL_HALF ? PixelType::Half : PixelType::Float;
  }
  // Which of X, Y, Z each layer has, in one pass: asked per channel of the whole list, this
  // was quadratic in the channels (6 s to open a file of 10,000 three-channel layers).
  enum : unsigned { kX = 1, kY = 2, kZ = 4 };
  std::unordered_map<std::string_view, unsigned> axes;
  for (const SortedChannel& ch : channels) {
    unsigned& flags = axes[ch.layer];
    if (OIIO::Strutil::iequals(ch.suffix, "X")) flags |= kX;
    if (OIIO::Strutil::iequals(ch.suffix, "Y")) flags |= kY;
    if (OIIO::Strutil::iequals(ch.suffix, "Z")) flags |= kZ;
  }
  for (SortedChannel& ch : channels) {
    const unsigned flags = axes[ch.layer];
    const bool position = (flags & kX) && (flags & (kY | kZ));
    ch.special = specialIndex(ch.suffix, position);
  }
  std::sort(channels.begin(), channels.end(), [](const SortedChannel& a, const SortedChannel& b) {
    if (a.layer != b.layer) return a.layer < b.layer;
    if (a.special != b.special) return a.special < b.special;
    return a.suffix < b.suffix;
  });
  for (const SortedChannel& ch : channels) {
    part.channelNames.emplace_back(ch.name);
    part.channelTypes.push_back(ch.type);
  }
  return true;
}

std::string_view oiioName(const char* exrName) {
  auto it = kOiioNames.find(exrName);
  return it == kOiioNames.end() ? std::string_view(exrName) : it->second;
}

// The attributes OIIO's reader sets around the file's own, in its order (the order decides
// which of two names equal but for case survives, and where).
bool readAttributes(exr_const_context_t context, int p, int partCount, const ExrPartHeader& part,
                    OIIO::ParamValueList& list, std::string& why) {
  setAttribute(list, ParamValue("oiio:ColorSpace", "Linear"));
  exr_tile_level_mode_t levels = EXR_TILE_ONE_LEVEL;
  exr_tile_round_mode_t rounding = EXR_TILE_ROUND_DOWN;
  uint32_t tileX = 0, tileY = 0;
  if (part.info.tiled &&
      exr_get_tile_descriptor(context, p, &tileX, &tileY, &levels, &rounding) == EXR_ERR_SUCCESS &&
      levels != EXR_TILE_ONE_LEVEL)
    setAttribute(list, ParamValue("openexr:roundingmode", int(rounding)));
  exr_envmap_t envmap;
  if (exr_attr_get_envmap(context, p, "envmap", &envmap) == EXR_ERR_SUCCESS) {
    const bool cube = envmap == EXR_ENVMAP_CUBE;
    setAttribute(
        list, ParamValue("textureformat", cube ? "CubeFace Environment" : "LatLong Environment"));
    if (!cube) setAttribute(list, ParamValue("oiio:updirection", "y"));
    setAttribute(list, ParamValue("oiio:sampleborder", 1));
  } else if (part.info.tiled && levels == EXR_TILE_MIPMAP_LEVELS) {
    setAttribute(list, ParamValue("textureformat", "Plain Texture"));
  }
  exr_compression_t compression;
  if (exr_get_compression(context, p, &compression) == EXR_ERR_SUCCESS)
    if (const char* name = compressionName(compression))
      setAttribute(list, ParamValue("compression", name));

  int32_t count = 0;
  if (exr_get_attribute_count(context, p, &count) != EXR_ERR_SUCCESS || count < 0) {
    why = "cannot count the attributes";
    return false;
  }
  for (int32_t i = 0; i < count; ++i) {  // sorted by name, as Imf::Header iterates
    const exr_attribute_t* attr = nullptr;
    if (exr_get_attribute_by_index(context, p, EXR_ATTR_LIST_SORTED_ORDER, i, &attr) !=
            EXR_ERR_SUCCESS ||
        !attr || !attr->name) {
      why = fmt::format("cannot read attribute {}", i);
      return false;
    }
    const std::string_view name = oiioName(attr->name);
    if (name.empty()) continue;
    ParamValue value;
    if (toParam(*attr, name, value, why))
      setAttribute(list, std::move(value));
    else if (!why.empty())
      return false;
  }

  // Derived as OIIO does: the y density, and the part name and count.
  auto floatAttribute = [&](std::string_view name) {  // ImageSpec::get_float_attribute
    auto it = list.find(name, OIIO::TypeUnknown, false);
    return it == list.end() ? 0.f : it->get_float();
  };
  const float a = floatAttribute("PixelAspectRatio");
  const float x = floatAttribute("XResolution");
  if (x != 0.f) {
    setAttribute(list, ParamValue("YResolution", x * (a != 0.f ? a : 1.f)));
    setAttribute(list, ParamValue("ResolutionUnit", "in"));
  }
  const char* partName = nullptr;
  if (exr_get_name(context, p, &partName) == EXR_ERR_SUCCESS && partName)
    setAttribute(list, ParamValue("oiio:subimagename", partName));
  setAttribute(list, ParamValue("oiio:subimages", partCount));
  return true;
}

// ImageSpec::get_string_attribute: a string attribute of that name in any case, or "".
std::string stringAttribute(const OIIO::ParamValueList& list, std::string_view name) {
  auto it = list.find(name, OIIO::TypeString, false);
  return it == list.end() ? "" : it->get_string();
}

// An inclusive EXR box as a Box2i (exclusive max). exr_header_check.cpp bounds the data
// window, not the display window: a hostile max of 2^31 - 1 wraps, as OIIO's int width does,
// without overflowing here.
int32_t wrapped(int64_t v) {
  return int32_t(uint32_t(uint64_t(v)));
}
Box2i windowOf(const exr_attr_box2i_t& box) {
  return Box2i{box.min.x, box.min.y, wrapped(int64_t(box.max.x) + 1),
               wrapped(int64_t(box.max.y) + 1)};
}

bool readPart(exr_const_context_t context, int p, int partCount, ExrPartHeader& part,
              std::string& why) {
  exr_storage_t storage;
  exr_attr_box2i_t data, display;
  const exr_attr_chlist_t* channels = nullptr;
  if (exr_get_storage(context, p, &storage) != EXR_ERR_SUCCESS ||
      exr_get_data_window(context, p, &data) != EXR_ERR_SUCCESS ||
      exr_get_display_window(context, p, &display) != EXR_ERR_SUCCESS ||
      exr_get_channels(context, p, &channels) != EXR_ERR_SUCCESS || !channels) {
    why = "a required attribute is missing";
    return false;
  }
  part.deep = storage == EXR_STORAGE_DEEP_SCANLINE || storage == EXR_STORAGE_DEEP_TILED;
  const bool tiled = storage == EXR_STORAGE_TILED || storage == EXR_STORAGE_DEEP_TILED;
  uint32_t tileX = 0, tileY = 0;
  exr_tile_level_mode_t levels = EXR_TILE_ONE_LEVEL;
  exr_tile_round_mode_t rounding = EXR_TILE_ROUND_DOWN;
  if (tiled) {
    if (exr_get_tile_descriptor(context, p, &tileX, &tileY, &levels, &rounding) !=
            EXR_ERR_SUCCESS ||
        tileX == 0 || tileY == 0 || tileX > uint32_t(INT32_MAX) || tileY > uint32_t(INT32_MAX)) {
      why = "a tiled part has no usable tile size";
      return false;
    }
  }
  part.info.dataWindow = windowOf(data);
  part.info.displayWindow = windowOf(display);
  // OIIO sizes a mip-mapped cube map's display window by its face: the data width squared.
  if (tiled && levels != EXR_TILE_ONE_LEVEL) {
    exr_envmap_t envmap;
    if (exr_attr_get_envmap(context, p, "envmap", &envmap) == EXR_ERR_SUCCESS &&
        envmap == EXR_ENVMAP_CUBE)
      part.info.displayWindow = {display.min.x, display.min.y,
                                 wrapped(int64_t(display.min.x) + part.info.dataWindow.width()),
                                 wrapped(int64_t(display.min.y) + part.info.dataWindow.width())};
  }
  part.info.tiled = tiled;
  part.tileHeight = tiled ? int(tileY) : 0;
  if (!readChannels(*channels, part, why)) return false;

  OIIO::ParamValueList list;
  if (!readAttributes(context, p, partCount, part, list, why)) return false;
  part.info.name = stringAttribute(list, "name");
  part.info.view = stringAttribute(list, "view");
  part.info.compression = stringAttribute(list, "compression");
  part.info.metadata = metadataFromParams(list, part.info.otherAttributes);
  return true;
}

}  // namespace

bool readCoreHeader(exr_const_context_t context, std::vector<ExrPartHeader>& parts,
                    std::string& why) {
  parts.clear();
  int count = 0;
  if (!context || exr_get_count(context, &count) != EXR_ERR_SUCCESS || count <= 0) {
    why = "OpenEXRCore found no parts";
    return false;
  }
  parts.resize(size_t(count));
  for (int p = 0; p < count; ++p)
    if (!readPart(context, p, count, parts[size_t(p)], why)) {
      why = fmt::format("part {}: {}", p, why);
      parts.clear();
      return false;
    }
  return true;
}

}  // namespace pf
