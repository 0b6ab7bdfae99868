// The scene sections: JSON -> SceneDesc, with every value range and reference
// checked where it is read, so each error points at the offending key.
#include "scene/scene_parser.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/limits.h"
#include "passes/pass_layout.h"
#include "scene/gltf_file.h"
#include "scene/scene_file.h"
#include "scene/scene_parse_internal.h"

namespace pf {

namespace fs = std::filesystem;
using nlohmann::json;

std::string readReference(const JsonNode& node, const NameList& list) {
  std::string name = node.name();
  if (!list.contains(name))
    node.fail(fmt::format(
        "unknown {} \"{}\"{}", list.what, name,
        list.names.empty() ? " (the scene declares none)" : didYouMean(name, list.names)));
  return name;
}

std::string readExistingFile(const JsonNode& node, const std::string& directory) {
  std::string file = node.string();
  if (file.empty()) node.fail("a file name must not be empty");
  fs::path path(file);
  if (path.is_relative()) path = fs::path(directory) / path;
  path = path.lexically_normal();
  std::error_code ec;
  if (!fs::exists(path, ec))
    node.fail(fmt::format("file not found: {}{}", path.string(),
                          fs::path(file).is_relative() ? " (relative to the scene file)" : ""));
  if (!fs::is_regular_file(path, ec)) node.fail("not a regular file: " + path.string());
  return path.string();
}

namespace {

// Sizes beyond these are typos (or would exhaust memory), not requests.
constexpr int kMaxResolution = 65536;
constexpr int kMaxSamples = 65536;
constexpr int kMaxTileSize = 4096;
constexpr int kMaxTraceDepth = 64;
constexpr int kMaxGatherRays = 65536;
constexpr int kMaxFrames = kMaxFramesInRange;  // frames in one range (core/limits.h)
constexpr int kMaxMotionSteps = 16;  // transform samples over the shutter

const std::vector<std::string> kSections = {"options", "camera",    "environment",
                                            "lights",  "shaders",   "materials",
                                            "objects", "instances", "outputs"};

const std::vector<std::pair<std::string, std::vector<std::string>>> kObjectTypeKeys = {
    {"mesh", {"file"}},
    {"gltf", {"file", "mesh"}},
    {"sphere", {"radius"}},
    {"quad", {"size"}},
    {"box", {"box_size"}}};

std::vector<std::string> typeNames(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& table) {
  std::vector<std::string> out;
  for (const auto& [type, keys] : table) out.push_back(type);
  return out;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  for (const std::string& s : b)
    if (std::find(a.begin(), a.end(), s) == a.end()) a.push_back(s);
  return a;
}

// An item with typed keys: unknown keys first (typos), then keys of another type.
std::string readTypedItem(
    const JsonNode& item, const std::string& what, const std::vector<std::string>& commonKeys,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& table) {
  std::vector<std::string> all = commonKeys;
  for (const auto& [type, keys] : table) all = concat(all, keys);
  item.expectObject(std::string(std::strchr("aeiou", what[0]) ? "an " : "a ") + what, all);
  std::string type = item.require("type").choice(typeNames(table));
  std::vector<std::string> allowed = commonKeys;
  for (const auto& [t, keys] : table)
    if (t == type) allowed = concat(allowed, keys);
  for (const auto& member : item.json().items())
    if (std::find(allowed.begin(), allowed.end(), member.key()) == allowed.end())
      item[member.key()].fail(fmt::format("\"{}\" does not apply to a {} {} (its keys: {})",
                                          member.key(), type, what, fmt::join(allowed, ", ")));
  return type;
}

void readInt(const JsonNode& obj, const std::string& key, int lo, int hi, int& out) {
  if (!obj.has(key)) return;
  JsonNode node = obj[key];
  int v = node.integer();
  if (v < lo) node.fail(fmt::format("{} must be at least {}, got {}", key, lo, v));
  if (v > hi) node.fail(fmt::format("{} = {} is too large (at most {})", key, v, hi));
  out = v;
}

void readPositive(const JsonNode& obj, const std::string& key, float& out) {
  if (!obj.has(key)) return;
  float v = obj[key].number();
  if (!(v > 0.f)) obj[key].fail(fmt::format("{} must be positive, got {}", key, v));
  out = v;
}

void readNonNegative(const JsonNode& obj, const std::string& key, float& out) {
  if (!obj.has(key)) return;
  float v = obj[key].number();
  if (v < 0.f) obj[key].fail(fmt::format("{} must not be negative, got {}", key, v));
  out = v;
}

// A vector used as a direction: any length but zero.
void readDirection(const JsonNode& obj, const std::string& key, Vec3& out) {
  if (!obj.has(key)) return;
  Vec3 v = obj[key].vec3();
  if (v.length() == 0.f) obj[key].fail(key + " is a zero-length vector");
  out = v;
}

// 16 numbers in Imath's row-vector layout: the translation in elements 12-14.
Mat4 readAffineMatrix(const JsonNode& node) {
  Mat4 m = node.matrix();
  if (m[0][3] != 0.f || m[1][3] != 0.f || m[2][3] != 0.f || m[3][3] != 1.f)
    node.fail(
        "not an affine matrix in the row-vector convention (p' = p * M): elements 3, 7 and 11 "
        "must be 0 and element 15 must be 1, the translation goes in elements 12, 13, 14 "
        "(transpose a column-vector matrix)");
  float det = m.determinant();
  if (!std::isfinite(det) || std::fabs(det) < 1e-30f) node.fail("the matrix is singular");
  return m;
}

float radians(float degrees) {
  return degrees * kPi / 180.f;
}

class SceneParser {
 public:
  SceneParser(const JsonSource& source, const json& root, std::string directory,
              const ShaderRegistry& registry, const LightRegistry& lights)
      : source_(source), root_(root), registry_(registry), lights_(lights) {
    refs_.directory = std::move(directory);
  }

  SceneDesc parse() {
    JsonNode root(source_, root_, "");
    root.expectObject("the scene", kSections);
    collectNames(root);
    SceneDesc scene;
    scene.options = options(section(root, "options"));
    scene.camera = camera(section(root, "camera"));
    scene.environment = environment(section(root, "environment"));
    for (const JsonNode& n : items(root, "lights")) scene.lights.push_back(light(n));
    for (const JsonNode& n : items(root, "shaders")) scene.shaders.push_back(shader(n));
    for (const JsonNode& n : items(root, "materials")) scene.materials.push_back(material(n));
    for (const JsonNode& n : items(root, "objects")) scene.objects.push_back(object(n));
    for (const JsonNode& n : items(root, "instances")) scene.instances.push_back(instance(n));
    scene.outputs = outputs(section(root, "outputs"), scene.lights);
    checkConnectionCycles(scene.shaders);
    checkLightShaders(scene, registry_);
    return scene;
  }

 private:
  // An absent section reads as an empty object: every key takes its default.
  JsonNode section(const JsonNode& root, const std::string& key) const {
    return root.has(key) ? root[key] : JsonNode(source_, empty_, "/" + key);
  }

  // The items of a list section (checked to be an array of objects by collectNames).
  std::vector<JsonNode> items(const JsonNode& root, const std::string& key) const {
    std::vector<JsonNode> out;
    if (!root.has(key)) return out;
    JsonNode list = root[key];
    for (size_t i = 0; i < list.size(); ++i) out.push_back(list[i]);
    return out;
  }

  // Names first, so references may point forward (a light's shader, a shader's lights).
  void collectNames(const JsonNode& root) {
    NameList instances{"instance"};
    const std::pair<const char*, NameList*> lists[] = {{"lights", &refs_.lights},
                                                       {"shaders", &refs_.shaders},
                                                       {"materials", &refs_.materials},
                                                       {"objects", &refs_.objects},
                                                       {"instances", &instances}};
    for (const auto& [key, list] : lists) {
      if (!root.has(key)) continue;
      JsonNode items = root[key];
      items.expectArray(std::string("the ") + key + " list");
      for (size_t i = 0; i < items.size(); ++i) {
        JsonNode item = items[i];
        if (!item.json().is_object())
          item.fail(fmt::format("expected a {} (a JSON object), got {}", list->what,
                                jsonExcerpt(item.json())));
        JsonNode name = item.require("name");
        if (list->contains(name.name()))
          name.fail(fmt::format("duplicate {} name \"{}\"", list->what, name.name()));
        list->add(name.name());
      }
    }
  }

  OptionsDesc options(const JsonNode& n) const {
    n.expectObject("options", {"width", "height", "samples", "tile_size", "shadows",
                               "max_reflection_depth", "max_refraction_depth", "final_gather",
                               "color", "frames", "fps", "motion_blur"});
    OptionsDesc o;
    o.where = n.where();
    readInt(n, "width", 1, kMaxResolution, o.width);
    readInt(n, "height", 1, kMaxResolution, o.height);
    if (static_cast<uint64_t>(o.width) * uint64_t(o.height) > limitAmount(Limit::Pixels))
      n.fail(fmt::format("{} x {} is too many pixels (the limit is {}; {})", o.width, o.height,
                         limitAmount(Limit::Pixels), limitHint(Limit::Pixels)));
    readInt(n, "samples", 1, kMaxSamples, o.samples);
    readInt(n, "tile_size", 1, kMaxTileSize, o.tileSize);
    n.read("shadows", o.shadows);
    readInt(n, "max_reflection_depth", 0, kMaxTraceDepth, o.maxReflectionDepth);
    readInt(n, "max_refraction_depth", 0, kMaxTraceDepth, o.maxRefractionDepth);
    if (n.has("final_gather")) {
      JsonNode fg = n["final_gather"];
      fg.expectObject("options.final_gather", {"enabled", "rays", "max_distance"});
      fg.read("enabled", o.finalGather.enabled);
      readInt(fg, "rays", 1, kMaxGatherRays, o.finalGather.rays);
      readNonNegative(fg, "max_distance", o.finalGather.maxDistance);
    }
    if (n.has("color")) {
      JsonNode c = n["color"];
      c.expectObject("options.color", {"config", "scene_color_space", "display", "view"});
      if (c.has("config")) o.color.configPath = readExistingFile(c["config"], refs_.directory);
      c.read("scene_color_space", o.color.sceneColorSpace);
      c.read("display", o.color.display);
      c.read("view", o.color.view);
    }
    if (n.has("frames")) o.frames = frames(n["frames"]);
    if (n.has("fps")) {
      o.fps = n["fps"].number();
      if (!(o.fps > 0.f && o.fps <= 1000.f))
        n["fps"].fail(fmt::format("fps must be in (0, 1000], got {}", o.fps));
    }
    if (n.has("motion_blur")) o.motionBlur = motionBlur(n["motion_blur"]);
    return o;
  }

  // {"start": A, "end": B, "step": S}: whole frames; only `start` gives a still's frame.
  FrameRangeDesc frames(const JsonNode& n) const {
    n.expectObject("options.frames", {"start", "end", "step"});
    FrameRangeDesc f;
    f.start = n.require("start").integer();
    f.end = f.start;
    if (n.has("end") && n["end"].integer() < f.start)
      n["end"].fail(fmt::format("end {} is before start {}", n["end"].integer(), f.start));
    readInt(n, "end", f.start, f.start + kMaxFrames - 1, f.end);
    f.endGiven = n.has("end");
    readInt(n, "step", 1, kMaxFrames, f.step);
    return f;
  }

  MotionBlurDesc motionBlur(const JsonNode& n) const {
    n.expectObject("options.motion_blur", {"enabled", "shutter_open", "shutter_close", "steps"});
    MotionBlurDesc m;
    n.read("enabled", m.enabled);
    n.read("shutter_open", m.shutterOpen);
    n.read("shutter_close", m.shutterClose);
    for (const char* key : {"shutter_open", "shutter_close"})
      if (n.has(key) && std::fabs(n[key].number()) > 1.f)
        n[key].fail(fmt::format("{} is {} frames from the frame: at most 1", key, n[key].number()));
    if (m.shutterClose < m.shutterOpen)
      n.fail(
          fmt::format("shutter_close {} is before shutter_open {}", m.shutterClose, m.shutterOpen));
    readInt(n, "steps", 2, kMaxMotionSteps, m.steps);
    return m;
  }

  CameraDesc camera(const JsonNode& n) const {
    n.expectObject("the camera",
                   {"projection", "eye", "target", "up", "fov", "ortho_height", "matrix"});
    CameraDesc c;
    c.where = n.where();
    if (n.has("projection")) c.projection = n["projection"].choice({"perspective", "orthographic"});
    if (n.has("fov")) {
      c.fovDegrees = n["fov"].number();
      if (!(c.fovDegrees > 0.f && c.fovDegrees < 180.f))
        n["fov"].fail(fmt::format("fov must be between 0 and 180 degrees, got {}", c.fovDegrees));
    }
    readPositive(n, "ortho_height", c.orthoHeight);
    if (n.has("matrix")) {
      for (const char* key : {"eye", "target", "up"})
        if (n.has(key))
          n[key].fail("give either \"matrix\" or \"eye\"/\"target\"/\"up\", not both");
      c.cameraToWorld = readAffineMatrix(n["matrix"]);
      return c;
    }
    n.read("eye", c.eye);
    n.read("target", c.target);
    readDirection(n, "up", c.up);
    JsonNode at = n.has("target") ? n["target"] : n;
    if (c.eye == c.target) at.fail("eye and target are the same point");
    if (cross(normalize(c.target - c.eye), normalize(c.up)).length() < 1e-6f)
      (n.has("up") ? n["up"] : n).fail("up is parallel to the view direction (eye -> target)");
    return c;
  }

  EnvironmentDesc environment(const JsonNode& n) const {
    // Every key is accepted for every type, so `--set environment.type=...` just works.
    n.expectObject("the environment",
                   {"type", "color", "file", "colorspace", "intensity", "rotation"});
    EnvironmentDesc e;
    e.where = n.where();
    if (n.has("type")) e.type = n["type"].choice(environmentTypes());
    n.read("color", e.color);
    if (n.has("file")) e.file = readExistingFile(n["file"], refs_.directory);
    n.read("colorspace", e.colorSpace);
    n.read("intensity", e.intensity);
    n.read("rotation", e.rotationDegrees);
    if (e.type == "latlong" && e.file.empty())
      n.fail("a latlong environment needs \"file\" (a lat-long image)");
    return e;
  }

  // A light: its keys are the rows of its type's table (shading/light_type.h).
  LightDesc light(const JsonNode& n) const {
    LightDesc l;
    l.where = n.where();
    std::vector<std::pair<std::string, std::vector<std::string>>> keysByType;
    for (const LightType* t : lights_.types()) {
      std::vector<std::string> keys;
      for (const ParamDecl& d : t->params) keys.push_back(d.name);
      keysByType.emplace_back(t->name, std::move(keys));
    }
    std::vector<std::string> commonKeys{"name", "type"};
    for (const ParamDecl& d : lightCommonParams()) commonKeys.push_back(d.name);
    l.type = readTypedItem(n, "light", commonKeys, keysByType);
    l.name = n["name"].name();
    const LightType& type = *lights_.find(l.type);
    for (const auto& member : n.json().items()) {
      if (member.key() == "name" || member.key() == "type") continue;
      l.params[member.key()] =
          readParamBinding(n[member.key()], *type.findParam(member.key()), refs_);
    }
    // The rules between values (penumbra within the cone, linear falloff, ...).
    LightInputs checked(l.name, l.where, type, l.params);
    return l;
  }

  ShaderDesc shader(const JsonNode& n) const {
    n.expectObject("a shader node", {"name", "type", "params"});
    ShaderDesc s;
    s.where = n.where();
    s.name = n["name"].name();
    JsonNode type = n.require("type");
    s.type = type.name();
    const ShaderType* t = registry_.find(s.type);
    if (!t) {
      const std::vector<std::string> known = registry_.names();
      type.fail(fmt::format(
          "unknown shader type \"{}\"{}", s.type,
          known.empty() ? " (no shader types are registered)" : didYouMean(s.type, known)));
    }
    if (n.has("params")) s.params = readShaderParams(n["params"], *t, refs_);
    return s;
  }

  MaterialDesc material(const JsonNode& n) const {
    n.expectObject("a material", {"name", "surface", "environment"});
    MaterialDesc m;
    m.where = n.where();
    m.name = n["name"].name();
    m.surface = readReference(n.require("surface"), refs_.shaders);
    if (n.has("environment")) m.environment = readReference(n["environment"], refs_.shaders);
    return m;
  }

  ObjectDesc object(const JsonNode& n) const {
    ObjectDesc o;
    o.where = n.where();
    o.type = readTypedItem(n, "object", {"name", "type"}, kObjectTypeKeys);
    o.name = n["name"].name();
    if (o.type == "mesh") {
      JsonNode file = n.require("file");
      o.file = readExistingFile(file, refs_.directory);
      std::string ext = fs::path(o.file).extension().string();
      std::transform(ext.begin(), ext.end(), ext.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (ext != ".obj") file.fail("a mesh file must be a Wavefront OBJ (.obj): " + o.file);
    }
    if (o.type == "gltf") {
      JsonNode file = n.require("file");
      o.file = readExistingFile(file, refs_.directory);
      if (!isGltfPath(o.file)) file.fail("a gltf file must be glTF 2.0 (.gltf or .glb): " + o.file);
      if (n.has("mesh")) o.gltfMesh = n["mesh"].string();
    }
    readPositive(n, "radius", o.radius);
    if (n.has("size")) {
      o.size = n["size"].vec2();
      if (!(o.size.x > 0.f && o.size.y > 0.f)) n["size"].fail("size must be positive in X and Z");
    }
    if (n.has("box_size")) {
      o.boxSize = n["box_size"].vec3();
      if (!(o.boxSize.x > 0.f && o.boxSize.y > 0.f && o.boxSize.z > 0.f))
        n["box_size"].fail("box_size must be positive in X, Y and Z");
    }
    return o;
  }

  InstanceDesc instance(const JsonNode& n) const {
    n.expectObject("an instance",
                   {"name", "object", "asset", "transform", "material", "label", "lights"});
    InstanceDesc i;
    i.where = n.where();
    i.name = n["name"].name();
    i.object = readReference(n.require("object"), refs_.objects);
    if (n.has("asset")) i.asset = n["asset"].name();
    if (n.has("transform")) i.transform = transform(n["transform"]);
    if (n.has("material")) i.material = readReference(n["material"], refs_.materials);
    n.read("label", i.label);
    if (n.has("lights")) {
      JsonNode lights = n["lights"];
      lights.expectArray("a list of light names");
      i.lights.emplace();
      for (size_t k = 0; k < lights.size(); ++k)
        i.lights->push_back(readReference(lights[k], refs_.lights));
    }
    return i;
  }

  // Scale, then rotate, then translate (row vectors: M = S * R * T), or a full matrix.
  Mat4 transform(const JsonNode& n) const {
    n.expectObject("a transform", {"translate", "rotate", "scale", "matrix"});
    if (n.has("matrix")) {
      for (const char* key : {"translate", "rotate", "scale"})
        if (n.has(key)) n[key].fail("give either \"matrix\" or translate/rotate/scale, not both");
      return readAffineMatrix(n["matrix"]);
    }
    Mat4 scale, rotate, translate;
    if (n.has("scale")) {
      JsonNode s = n["scale"];
      if (!s.json().is_number() && !(s.json().is_array() && s.size() == 3))
        s.fail("expected a scale: a number or 3 numbers [x, y, z], got " + jsonExcerpt(s.json()));
      Vec3 v = s.json().is_number() ? Vec3(s.number()) : s.vec3();
      if (v.x == 0.f || v.y == 0.f || v.z == 0.f)
        s.fail("a zero scale makes the transform singular");
      scale.setScale(v);
    }
    if (n.has("rotate")) {
      JsonNode r = n["rotate"];
      if (r.json().is_object()) {
        r.expectObject("an axis-angle rotation", {"axis", "angle"});
        JsonNode axis = r.require("axis");
        Vec3 v = axis.vec3();
        if (v.length() == 0.f) axis.fail("axis is a zero-length vector");
        rotate.setAxisAngle(normalize(v), radians(r.require("angle").number()));
      } else {
        if (!r.json().is_array())
          r.fail(
              "expected a rotation: [x, y, z] degrees or {\"axis\": [x, y, z], \"angle\": "
              "degrees}, got " +
              jsonExcerpt(r.json()));
        Vec3 degrees = r.vec3();
        rotate.setEulerAngles(Vec3(radians(degrees.x), radians(degrees.y), radians(degrees.z)));
      }
    }
    if (n.has("translate")) translate.setTranslation(n["translate"].vec3());
    return scale * rotate * translate;
  }

  OutputDesc outputs(const JsonNode& n, const std::vector<LightDesc>& lights) const {
    n.expectObject("outputs", {"exr", "preview", "passes", "pixel_types", "compression",
                               "multipart", "light_groups", "crypto_depth"});
    OutputDesc o;
    o.where = n.where();
    if (n.has("exr")) o.exr = n["exr"].name();
    n.read("preview", o.preview);
    if (n.has("passes")) {
      o.passes = n["passes"].names();
      if (o.passes.empty()) n["passes"].fail("the list of passes is empty");
      for (size_t i = 1; i < o.passes.size(); ++i)
        if (std::find(o.passes.begin(), o.passes.begin() + static_cast<long>(i), o.passes[i]) !=
            o.passes.begin() + static_cast<long>(i))
          n["passes"][i].fail("pass \"" + o.passes[i] + "\" is listed twice");
      for (size_t i = 0; i < o.passes.size(); ++i)
        if (const std::string why = passNameProblem(o.passes[i]); !why.empty())
          n["passes"][i].fail(why);
    }
    if (n.has("pixel_types")) {
      JsonNode types = n["pixel_types"];
      if (!types.json().is_object())
        types.fail("expected an object of pass: \"half\" | \"float\", got " +
                   jsonExcerpt(types.json()));
      for (const auto& item : types.json().items())
        o.pixelTypes[item.key()] = types[item.key()].choice({"half", "float"}) == "half"
                                       ? PixelType::Half
                                       : PixelType::Float;
    }
    if (n.has("compression")) o.write.compression = n["compression"].name();
    n.read("multipart", o.write.multipart);
    n.read("crypto_depth", o.cryptoDepth);
    if (o.cryptoDepth < 1 || o.cryptoDepth > 32)
      n["crypto_depth"].fail(fmt::format(
          "crypto_depth {} is not between 1 and 32 (ranks per Cryptomatte pass)", o.cryptoDepth));
    if (n.has("light_groups")) {
      // Lights without a group form the group "default" (docs/passes.md).
      std::vector<std::string> used;
      for (const LightDesc& l : lights) {
        const std::string group = l.group().empty() ? "default" : l.group();
        if (std::find(used.begin(), used.end(), group) == used.end()) used.push_back(group);
      }
      o.lightGroups = n["light_groups"].names();
      for (size_t i = 0; i < o.lightGroups.size(); ++i)
        if (std::find(used.begin(), used.end(), o.lightGroups[i]) == used.end())
          n["light_groups"][i].fail(fmt::format(
              "no light is in group \"{}\"{}", o.lightGroups[i],
              used.empty() ? " (the scene has no lights)" : didYouMean(o.lightGroups[i], used)));
    }
    // The group of light-group passes is empty without groups: say so here, located,
    // rather than as an unknown pass whose list of valid names holds it.
    const bool grouped = !o.lightGroups.empty() ||
                         std::any_of(lights.begin(), lights.end(),
                                     [](const LightDesc& l) { return !l.group().empty(); });
    for (size_t i = 0; i < o.passes.size() && !grouped; ++i)
      if (o.passes[i] == "light_groups")
        n["passes"][i].fail(
            "the pass group \"light_groups\" is empty: the scene has no light groups (give "
            "lights a \"group\", or leave \"light_groups\" out of the passes)");
    return o;
  }

  const JsonSource& source_;
  const json& root_;  // the source's, or one frame of it (scene_file.cpp)
  const ShaderRegistry& registry_;
  const LightRegistry& lights_;
  SceneRefs refs_;
  const json empty_ = json::object();
};

}  // namespace

std::string absoluteDirectory(const std::string& directory) {
  std::string dir = fs::absolute(directory.empty() ? "." : directory).lexically_normal().string();
  if (dir.size() > 1 && dir.back() == '/') dir.pop_back();
  return dir;
}

SceneDesc parseSceneJson(const JsonSource& source, const json& root, const std::string& directory,
                         const ShaderRegistry& shaders, const LightRegistry& lights) {
  std::string dir = absoluteDirectory(directory);
  SceneDesc scene = SceneParser(source, root, dir, shaders, lights).parse();
  scene.file = source.fileName();
  scene.directory = dir;
  return scene;
}

SceneDesc parseSceneText(const std::string& text, const std::string& fileName,
                         const std::string& directory, const std::vector<std::string>& overrides,
                         const ShaderRegistry& shaders, const LightRegistry& lights) {
  SceneFile file(text, fileName, directory, overrides, shaders, lights);
  return file.at(file.stillFrame());
}

SceneDesc loadSceneFile(const std::string& path, const std::vector<std::string>& overrides,
                        const ShaderRegistry& shaders, const LightRegistry& lights) {
  SceneFile file = SceneFile::load(path, overrides, shaders, lights);
  return file.at(file.stillFrame());
}

}  // namespace pf
