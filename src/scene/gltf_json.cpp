// The raw JSON of a glTF file: the GLB container, the field checks tinygltf leaves out, and
// the locations of glTF pointers.
#include "scene/gltf_json.h"

#include <fmt/core.h>

#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/json_source.h"

namespace pf {
namespace {

using json = nlohmann::json;

uint32_t littleEndian32(const std::string& bytes, size_t at) {
  const auto* p = reinterpret_cast<const unsigned char*>(bytes.data() + at);
  return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// "2.0", "2.1": a major.minor version whose major is 2.
bool isVersion2(const std::string& v) {
  if (v.size() < 3 || v.compare(0, 2, "2.") != 0) return false;
  for (size_t i = 2; i < v.size(); ++i)
    if (v[i] < '0' || v[i] > '9') return false;
  return true;
}

// The field checks, one function per kind of glTF object; `p` is the object's pointer.
class FieldCheck {
 public:
  FieldCheck(const GltfJson& g, const json& root) : g_(g), root_(root) {}

  void all() {
    if (!root_.is_object()) g_.fail("", "expected a JSON object, got " + jsonExcerpt(root_));
    asset();
    const json* required = arrayAt(root_, "", "extensionsRequired");
    if (required)
      for (size_t i = 0; i < required->size(); ++i)
        string((*required)[i], "/extensionsRequired/" + std::to_string(i));
    if (const json* s = member(root_, "scene")) index(*s, "/scene", "scenes");
    each("scenes", [&](const json& s, const std::string& p) { indices(s, p, "nodes", "nodes"); });
    each("nodes", [&](const json& n, const std::string& p) { node(n, p); });
    each("meshes", [&](const json& m, const std::string& p) { mesh(m, p); });
    each("accessors", [&](const json& a, const std::string& p) { accessor(a, p); });
    each("bufferViews", [&](const json& v, const std::string& p) { bufferView(v, p); });
    each("buffers", [&](const json& b, const std::string& p) { buffer(b, p); });
    each("materials", [&](const json& m, const std::string& p) { material(m, p); });
    each("textures",
         [&](const json& t, const std::string& p) { indexAt(t, p, "source", "images"); });
    each("images", [&](const json& i, const std::string& p) {
      if (!member(i, "uri") && !member(i, "bufferView"))
        g_.fail(p, "an image needs a `uri` or a `bufferView`");
      stringAt(i, p, "uri");
      stringAt(i, p, "mimeType");
      indexAt(i, p, "bufferView", "bufferViews");
    });
    each("cameras", [&](const json& c, const std::string& p) { camera(c, p); });
    if (const json* lights = punctualLights())
      for (size_t i = 0; i < lights->size(); ++i)
        light((*lights)[i], "/extensions/KHR_lights_punctual/lights/" + std::to_string(i));
  }

 private:
  static const json* member(const json& object, const char* key) {
    if (!object.is_object()) return nullptr;
    auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }
  static std::string at(const std::string& p, const char* key) { return p + "/" + key; }

  size_t count(const char* array) const {
    const json* a = member(root_, array);
    return a && a->is_array() ? a->size() : 0;
  }
  const json* punctualLights() const {
    const json* e = member(root_, "extensions");
    const json* k = e ? member(*e, "KHR_lights_punctual") : nullptr;
    if (!k) return nullptr;
    object(*k, "/extensions/KHR_lights_punctual", "the KHR_lights_punctual extension");
    return arrayAt(*k, "/extensions/KHR_lights_punctual", "lights");
  }

  void object(const json& v, const std::string& p, const char* what) const {
    if (!v.is_object())
      g_.fail(p, fmt::format("expected {} (an object), got {}", what, jsonExcerpt(v)));
  }
  const json* arrayAt(const json& o, const std::string& p, const char* key) const {
    const json* v = member(o, key);
    if (v && !v->is_array()) g_.fail(at(p, key), "expected an array, got " + jsonExcerpt(*v));
    return v;
  }
  // Every item of the top-level array `name`, which must be an array of objects.
  template <typename Check>
  void each(const char* name, Check check) const {
    const json* a = arrayAt(root_, "", name);
    if (!a) return;
    for (size_t i = 0; i < a->size(); ++i) {
      const std::string p = fmt::format("/{}/{}", name, i);
      object((*a)[i], p, "an object");
      check((*a)[i], p);
    }
  }

  void string(const json& v, const std::string& p) const {
    if (!v.is_string()) g_.fail(p, "expected a string, got " + jsonExcerpt(v));
  }
  void stringAt(const json& o, const std::string& p, const char* key, bool required = false) const {
    if (const json* v = member(o, key))
      string(*v, at(p, key));
    else if (required)
      g_.fail(p, fmt::format("`{}` is required", key));
  }
  void number(const json& v, const std::string& p) const {
    if (!v.is_number()) g_.fail(p, "expected a number, got " + jsonExcerpt(v));
    if (std::fabs(v.get<double>()) > FLT_MAX)
      g_.fail(p, fmt::format("{} is out of float range", jsonExcerpt(v)));
  }
  void numberAt(const json& o, const std::string& p, const char* key, bool required = false) const {
    if (const json* v = member(o, key))
      number(*v, at(p, key));
    else if (required)
      g_.fail(p, fmt::format("`{}` is required", key));
  }
  // An array of exactly `size` numbers.
  void numbersAt(const json& o, const std::string& p, const char* key, size_t size) const {
    const json* v = arrayAt(o, p, key);
    if (!v) return;
    if (v->size() != size)
      g_.fail(at(p, key), fmt::format("expected {} numbers, got {}", size, v->size()));
    for (size_t i = 0; i < size; ++i) number((*v)[i], at(p, key) + "/" + std::to_string(i));
  }
  void integer(const json& v, const std::string& p, int64_t min, int64_t max) const {
    if (!v.is_number_integer()) g_.fail(p, "expected an integer, got " + jsonExcerpt(v));
    // An unsigned value past INT64_MAX is past any range here.
    const bool over = v.is_number_unsigned() && v.get<uint64_t>() > uint64_t(INT64_MAX);
    const int64_t i = over ? INT64_MAX : v.get<int64_t>();
    if (i >= min && i <= max) return;
    if (max != INT64_MAX)
      g_.fail(p, fmt::format("{} is not between {} and {}", jsonExcerpt(v), min, max));
    g_.fail(p, fmt::format("{} is {}, expected at least {}", jsonExcerpt(v),
                           i < 0 ? "negative" : "too small", min));
  }
  void unsignedAt(const json& o, const std::string& p, const char* key, bool required = false,
                  int64_t min = 0) const {
    if (const json* v = member(o, key))
      integer(*v, at(p, key), min, INT64_MAX);
    else if (required)
      g_.fail(p, fmt::format("`{}` is required", key));
  }
  // An index into the top-level array `target`.
  void index(const json& v, const std::string& p, const char* target) const {
    if (!v.is_number_integer()) g_.fail(p, "expected an index, got " + jsonExcerpt(v));
    const size_t n = count(target);
    if (v.is_number_unsigned() && v.get<uint64_t>() < n) return;
    g_.fail(p, fmt::format("index {} is not in `{}`, which has {} item{}", jsonExcerpt(v), target,
                           n, n == 1 ? "" : "s"));
  }
  void indexAt(const json& o, const std::string& p, const char* key, const char* target,
               bool required = false) const {
    if (const json* v = member(o, key))
      index(*v, at(p, key), target);
    else if (required)
      g_.fail(p, fmt::format("`{}` is required", key));
  }
  void indices(const json& o, const std::string& p, const char* key, const char* target) const {
    const json* v = arrayAt(o, p, key);
    if (!v) return;
    for (size_t i = 0; i < v->size(); ++i)
      index((*v)[i], at(p, key) + "/" + std::to_string(i), target);
  }
  const json* objectAt(const json& o, const std::string& p, const char* key, const char* what,
                       bool required = false) const {
    const json* v = member(o, key);
    if (v)
      object(*v, at(p, key), what);
    else if (required)
      g_.fail(p, fmt::format("`{}` is required", key));
    return v;
  }
  const json* extensionAt(const json& o, const std::string& p, const char* name) const {
    const json* e = objectAt(o, p, "extensions", "extensions");
    return e ? objectAt(*e, at(p, "extensions"), name, name) : nullptr;
  }

  void asset() const {
    const json* a = objectAt(root_, "", "asset", "the asset", true);
    const json* version = member(*a, "version");
    if (!version) g_.fail("/asset", "`version` is required");
    string(*version, "/asset/version");
    if (!isVersion2(version->get<std::string>()))
      g_.fail("/asset/version",
              fmt::format("glTF version {} is not 2.x, the version passforge reads",
                          jsonExcerpt(*version)));
    if (const json* min = member(*a, "minVersion")) {
      string(*min, "/asset/minVersion");
      if (!isVersion2(min->get<std::string>()))
        g_.fail("/asset/minVersion",
                fmt::format("minimum glTF version {} is not 2.x, the version passforge reads",
                            jsonExcerpt(*min)));
    }
  }

  void node(const json& n, const std::string& p) const {
    stringAt(n, p, "name");
    indexAt(n, p, "camera", "cameras");
    indexAt(n, p, "mesh", "meshes");
    indices(n, p, "children", "nodes");
    numbersAt(n, p, "matrix", 16);
    numbersAt(n, p, "translation", 3);
    numbersAt(n, p, "rotation", 4);
    numbersAt(n, p, "scale", 3);
    if (const json* l = extensionAt(n, p, "KHR_lights_punctual")) {
      const json* lights = punctualLights();
      const std::string lp = p + "/extensions/KHR_lights_punctual";
      if (!member(*l, "light")) g_.fail(lp, "`light` is required");
      if (!lights || lights->empty())
        g_.fail(at(lp, "light"), "the file defines no KHR_lights_punctual lights");
      integer((*l)["light"], at(lp, "light"), 0, static_cast<int64_t>(lights->size()) - 1);
    }
  }

  void mesh(const json& m, const std::string& p) const {
    stringAt(m, p, "name");
    const json* prims = arrayAt(m, p, "primitives");
    if (!prims) g_.fail(p, "`primitives` is required");
    for (size_t i = 0; i < prims->size(); ++i) {
      const std::string pp = at(p, "primitives") + "/" + std::to_string(i);
      const json& prim = (*prims)[i];
      object(prim, pp, "a primitive");
      const json* attributes = objectAt(prim, pp, "attributes", "the attributes", true);
      for (const auto& [name, accessor] : attributes->items())
        index(accessor, at(pp, "attributes") + "/" + escapeJsonPointer(name), "accessors");
      indexAt(prim, pp, "indices", "accessors");
      indexAt(prim, pp, "material", "materials");
      if (const json* mode = member(prim, "mode")) integer(*mode, at(pp, "mode"), 0, 6);
    }
  }

  void accessor(const json& a, const std::string& p) const {
    indexAt(a, p, "bufferView", "bufferViews");
    unsignedAt(a, p, "byteOffset");
    if (!member(a, "componentType")) g_.fail(p, "`componentType` is required");
    integer(a["componentType"], at(p, "componentType"), 0, INT32_MAX);
    unsignedAt(a, p, "count", true);
    stringAt(a, p, "type", true);
    if (const json* n = member(a, "normalized"); n && !n->is_boolean())
      g_.fail(at(p, "normalized"), "expected true or false, got " + jsonExcerpt(*n));
  }

  void bufferView(const json& v, const std::string& p) const {
    indexAt(v, p, "buffer", "buffers", true);
    unsignedAt(v, p, "byteOffset");
    unsignedAt(v, p, "byteLength", true, 1);
    if (const json* s = member(v, "byteStride")) integer(*s, at(p, "byteStride"), 4, 252);
  }

  // A data: URI must hold exactly byteLength bytes (tinygltf's message would quote it whole).
  void buffer(const json& b, const std::string& p) const {
    unsignedAt(b, p, "byteLength", true, 1);
    stringAt(b, p, "uri");
    const json* uri = member(b, "uri");
    if (!uri || uri->get_ref<const std::string&>().compare(0, 5, "data:") != 0) return;
    const std::string& text = uri->get_ref<const std::string&>();
    const size_t comma = text.find(',');
    if (comma == std::string::npos || comma < 7 || text.compare(comma - 7, 7, ";base64") != 0)
      g_.fail(at(p, "uri"), "a data URI must be base64: data:<media type>;base64,<data>");
    const size_t chars = text.size() - comma - 1;
    for (size_t i = comma + 1; i < text.size(); ++i) {
      const unsigned char c = static_cast<unsigned char>(text[i]);
      if (!std::isalnum(c) && c != '+' && c != '/' && !(c == '=' && i + 2 >= text.size()))
        g_.fail(at(p, "uri"), fmt::format("the data URI is not base64: byte {} of it is {}", i,
                                          jsonExcerpt(json(std::string(1, text[i])))));
    }
    const size_t padding =
        (chars > 0 && text.back() == '=') + (chars > 1 && text[text.size() - 2] == '=');
    if (chars % 4 == 1)
      g_.fail(at(p, "uri"),
              fmt::format("the data URI's base64 text of {} characters is cut short", chars));
    const uint64_t bytes = chars / 4 * 3 + (chars % 4 == 0 ? 0 : chars % 4 - 1) - padding;
    const uint64_t declared = b["byteLength"].get<uint64_t>();
    if (bytes != declared)
      g_.fail(at(p, "byteLength"), fmt::format("byteLength {} differs from the {} bytes of the "
                                               "buffer's data URI",
                                               declared, bytes));
  }

  void textureInfo(const json& o, const std::string& p, const char* key) const {
    if (const json* t = objectAt(o, p, key, "a texture reference")) {
      indexAt(*t, at(p, key), "index", "textures", true);
      unsignedAt(*t, at(p, key), "texCoord");
    }
  }

  void material(const json& m, const std::string& p) const {
    stringAt(m, p, "name");
    if (const json* pbr = objectAt(m, p, "pbrMetallicRoughness", "pbrMetallicRoughness")) {
      const std::string pp = at(p, "pbrMetallicRoughness");
      numbersAt(*pbr, pp, "baseColorFactor", 4);
      numberAt(*pbr, pp, "metallicFactor");
      numberAt(*pbr, pp, "roughnessFactor");
      textureInfo(*pbr, pp, "baseColorTexture");
    }
    numbersAt(m, p, "emissiveFactor", 3);
    const std::string ep = at(p, "extensions");
    if (const json* s = extensionAt(m, p, "KHR_materials_specular")) {
      numberAt(*s, at(ep, "KHR_materials_specular"), "specularFactor");
      numbersAt(*s, at(ep, "KHR_materials_specular"), "specularColorFactor", 3);
    }
    if (const json* e = extensionAt(m, p, "KHR_materials_ior"))
      numberAt(*e, at(ep, "KHR_materials_ior"), "ior");
    if (const json* e = extensionAt(m, p, "KHR_materials_emissive_strength"))
      numberAt(*e, at(ep, "KHR_materials_emissive_strength"), "emissiveStrength");
  }

  void camera(const json& c, const std::string& p) const {
    stringAt(c, p, "name");
    stringAt(c, p, "type", true);
    if (const json* v = objectAt(c, p, "perspective", "the perspective projection")) {
      const std::string pp = at(p, "perspective");
      numberAt(*v, pp, "yfov", true);
      numberAt(*v, pp, "znear", true);
      numberAt(*v, pp, "zfar");
      numberAt(*v, pp, "aspectRatio");
      if (const json* a = member(*v, "aspectRatio"); a && !(a->get<double>() > 0.0))
        g_.fail(at(pp, "aspectRatio"),
                fmt::format("the aspect ratio {} is not > 0", jsonExcerpt(*a)));
    }
    if (const json* o = objectAt(c, p, "orthographic", "the orthographic projection")) {
      const std::string op = at(p, "orthographic");
      for (const char* key : {"xmag", "ymag", "znear", "zfar"}) numberAt(*o, op, key, true);
    }
  }

  void light(const json& l, const std::string& p) const {
    object(l, p, "a light");
    stringAt(l, p, "name");
    stringAt(l, p, "type", true);
    numbersAt(l, p, "color", 3);
    numberAt(l, p, "intensity");
    numberAt(l, p, "range");
    if (const json* type = member(l, "type"); *type == "spot" && !member(l, "spot"))
      g_.fail(p, "a spot light needs `spot`, its cone angles");
    if (const json* s = objectAt(l, p, "spot", "the spot cone"))
      for (const char* key : {"innerConeAngle", "outerConeAngle"}) numberAt(*s, at(p, "spot"), key);
  }

  const GltfJson& g_;
  const json& root_;
};

}  // namespace

std::string cutMessage(const std::string& text, size_t maxBytes) {
  if (text.size() <= maxBytes) return text;
  size_t cut = maxBytes;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return fmt::format("{}... ({} bytes more)", text.substr(0, cut), text.size() - cut);
}

GltfJson::GltfJson(std::string path, std::string fileBytes)
    : path_(std::move(path)), bytes_(std::move(fileBytes)) {
  const std::string& bytes = bytes_;
  binary_ = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
  if (binary_) {
    // 12 bytes of header (magic, version, length), then chunks of length, type, data.
    const SourceLocation file{path_, "", 0, 0};
    if (bytes.size() < 20)
      throw InputError(file, fmt::format("invalid glTF: a GLB file of {} bytes has no JSON chunk",
                                         bytes.size()));
    const uint32_t version = littleEndian32(bytes, 4);
    if (version != 2)
      throw InputError(file, fmt::format("invalid glTF: GLB container version {} (at byte 4); "
                                         "passforge reads version 2 only",
                                         version));
    const uint32_t length = littleEndian32(bytes, 8);
    const uint64_t jsonLength = littleEndian32(bytes, 12);
    if (length > bytes.size() || 20 + jsonLength > length)
      throw InputError(file, fmt::format("invalid glTF: the GLB header declares {} bytes and a "
                                         "JSON chunk of {} bytes; the file has {}",
                                         length, jsonLength, bytes.size()));
    if (bytes.compare(16, 4, "JSON") != 0)
      throw InputError(file, "invalid glTF: the first GLB chunk (at byte 12) is not of type JSON");
    textStart_ = 20;
    textSize_ = static_cast<size_t>(jsonLength);
  } else {
    textSize_ = bytes.size();
  }
  // tinygltf converts JSON values recursively: 100 000 nested arrays in `extras` overflowed
  // the stack (SIGSEGV). The limit of every JSON reader here applies (kMaxJsonDepth).
  if (const size_t deep = findTooDeepNesting(text()); deep != SIZE_MAX) {
    if (!binary_) JsonSource(std::string(text()), path_, "invalid glTF: ");  // throws, located
    throw InputError(SourceLocation{path_, "", 0, 0},
                     fmt::format("invalid glTF: nesting deeper than {} levels of arrays and "
                                 "objects (at byte {} of the file)",
                                 kMaxJsonDepth, textStart_ + deep));
  }
}

GltfJson::~GltfJson() = default;

SourceLocation GltfJson::locate(const std::string& pointer) const {
  if (binary_ || unlocatable_) return SourceLocation{path_, pointer, 0, 0};
  if (!located_) {
    try {
      located_ = std::make_unique<JsonSource>(std::string(text()), path_);
    } catch (const InputError&) {  // e.g. duplicate keys, which tinygltf lets pass
      unlocatable_ = true;
      return SourceLocation{path_, pointer, 0, 0};
    }
  }
  return located_->locate(pointer);
}

void GltfJson::fail(const std::string& pointer, const std::string& what) const {
  throw InputError(locate(pointer), "invalid glTF: " + what);
}

void GltfJson::checkFields() const {
  // Parsed here and dropped after: the model tinygltf makes is what the reader keeps.
  const std::string_view t = text();
  const json root = json::parse(t.begin(), t.end(), nullptr, false);
  if (!root.is_discarded()) {
    FieldCheck(*this, root).all();
    return;
  }
  // Not JSON: JsonSource says where (line:column), and why, as for a scene file; what it
  // accepts (comments) is left to tinygltf to refuse.
  if (!binary_) JsonSource(std::string(t), path_, "invalid glTF: invalid JSON: ");
}

}  // namespace pf
