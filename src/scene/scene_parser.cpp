// The scene sections: JSON -> SceneDesc, with every value range and reference
// checked where it is read, so each error points at the offending key.
#include "scene/scene_parser.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/limits.h"
#include "passes/pass_layout.h"
#include "scene/gltf_file.h"
#include "scene/object_types.h"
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

void readPositive(JsonObjectReader& item, const std::string& key, float& out) {
  std::optional<JsonNode> node = item.find(key);
  if (!node) return;
  float v = node->number();
  if (!(v > 0.f)) node->fail(fmt::format("{} must be positive, got {}", key, v));
  out = v;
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

// The end of an item with a type (a light, an object): an unknown key first (a typo, with
// the other types' keys as did-you-mean candidates too), then a key of another type.
void reportTypedItemKeys(const JsonObjectReader& item, const std::string& type,
                         const std::string& what, const std::vector<std::string>& otherTypesKeys) {
  const std::vector<std::string> unread = item.unreadKeys();
  for (const std::string& key : unread)
    if (std::find(otherTypesKeys.begin(), otherTypesKeys.end(), key) == otherTypesKeys.end())
      item.failUnknownKey(key, otherTypesKeys);
  if (!unread.empty())
    item.node()[unread.front()].fail(fmt::format("\"{}\" does not apply to a {} {} (its keys: {})",
                                                 unread.front(), type, what,
                                                 fmt::join(item.knownKeys(), ", ")));
}

void readNonNegative(JsonObjectReader& obj, const std::string& key, float& out) {
  std::optional<JsonNode> node = obj.find(key);
  if (!node) return;
  float v = node->number();
  if (v < 0.f) node->fail(fmt::format("{} must not be negative, got {}", key, v));
  out = v;
}

// A vector used as a direction: any length but zero.
void readDirection(JsonObjectReader& obj, const std::string& key, Vec3& out) {
  std::optional<JsonNode> node = obj.find(key);
  if (!node) return;
  Vec3 v = node->vec3();
  if (v.length() == 0.f) node->fail(key + " is a zero-length vector");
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
    JsonObjectReader root(JsonNode(source_, root_, ""), "the scene");
    const JsonNode options = section(root, "options");
    const JsonNode camera = section(root, "camera");
    const JsonNode environment = section(root, "environment");
    const std::vector<JsonNode> lights = items(root, "lights");
    const std::vector<JsonNode> shaders = items(root, "shaders");
    const std::vector<JsonNode> materials = items(root, "materials");
    const std::vector<JsonNode> objects = items(root, "objects");
    const std::vector<JsonNode> instances = items(root, "instances");
    const JsonNode outputs = section(root, "outputs");
    root.reportUnread();  // a misspelt section first: the sections read fine without it
    NameList instanceNames{"instance"};
    collectNames(lights, refs_.lights);
    collectNames(shaders, refs_.shaders);
    collectNames(materials, refs_.materials);
    collectNames(objects, refs_.objects);
    collectNames(instances, instanceNames);
    SceneDesc scene;
    scene.options = this->options(JsonObjectReader(options, "options"));
    scene.camera = this->camera(JsonObjectReader(camera, "the camera"));
    scene.environment = this->environment(JsonObjectReader(environment, "the environment"));
    for (const JsonNode& n : lights) scene.lights.push_back(light(JsonObjectReader(n, "a light")));
    for (const JsonNode& n : shaders)
      scene.shaders.push_back(shader(JsonObjectReader(n, "a shader node")));
    for (const JsonNode& n : materials)
      scene.materials.push_back(material(JsonObjectReader(n, "a material")));
    for (const JsonNode& n : objects)
      scene.objects.push_back(object(JsonObjectReader(n, "an object")));
    for (const JsonNode& n : instances)
      scene.instances.push_back(instance(JsonObjectReader(n, "an instance")));
    scene.outputs = this->outputs(JsonObjectReader(outputs, "outputs"), scene.lights);
    checkConnectionCycles(scene.shaders);
    checkLightShaders(scene, registry_);
    return scene;
  }

 private:
  // An absent section reads as an empty object: every key takes its default.
  JsonNode section(JsonObjectReader& root, const std::string& key) const {
    std::optional<JsonNode> node = root.find(key);
    return node ? *node : JsonNode(source_, empty_, "/" + key);
  }

  std::vector<JsonNode> items(JsonObjectReader& root, const std::string& key) const {
    return root.items(key, "the " + key + " list");
  }

  // Names first, so references may point forward (a light's shader, a shader's lights).
  void collectNames(const std::vector<JsonNode>& items, NameList& list) const {
    for (const JsonNode& item : items) {
      if (!item.json().is_object())
        item.fail(fmt::format("expected a {} (a JSON object), got {}", list.what,
                              jsonExcerpt(item.json())));
      JsonNode name = item.require("name");
      if (list.contains(name.name()))
        name.fail(fmt::format("duplicate {} name \"{}\"", list.what, name.name()));
      list.add(name.name());
    }
  }

  OptionsDesc options(JsonObjectReader n) const {
    OptionsDesc o;
    o.where = n.where();
    n.read("width", o.width, 1, kMaxResolution);
    n.read("height", o.height, 1, kMaxResolution);
    if (static_cast<uint64_t>(o.width) * uint64_t(o.height) > limitAmount(Limit::Pixels))
      n.fail(fmt::format("{} x {} is too many pixels (the limit is {}; {})", o.width, o.height,
                         limitAmount(Limit::Pixels), limitHint(Limit::Pixels)));
    n.read("samples", o.samples, 1, kMaxSamples);
    n.read("tile_size", o.tileSize, 1, kMaxTileSize);
    n.read("shadows", o.shadows);
    n.read("max_reflection_depth", o.maxReflectionDepth, 0, kMaxTraceDepth);
    n.read("max_refraction_depth", o.maxRefractionDepth, 0, kMaxTraceDepth);
    if (std::optional<JsonObjectReader> fg = n.object("final_gather", "options.final_gather")) {
      fg->read("enabled", o.finalGather.enabled);
      fg->read("rays", o.finalGather.rays, 1, kMaxGatherRays);
      readNonNegative(*fg, "max_distance", o.finalGather.maxDistance);
      fg->reportUnread();
    }
    if (std::optional<JsonObjectReader> c = n.object("color", "options.color")) {
      if (std::optional<JsonNode> config = c->find("config"))
        o.color.configPath = readExistingFile(*config, refs_.directory);
      c->read("scene_color_space", o.color.sceneColorSpace);
      c->read("display", o.color.display);
      c->read("view", o.color.view);
      c->reportUnread();
    }
    if (std::optional<JsonObjectReader> f = n.object("frames", "options.frames"))
      o.frames = frames(*f);
    if (std::optional<JsonNode> fps = n.find("fps")) {
      o.fps = fps->number();
      if (!(o.fps > 0.f && o.fps <= 1000.f))
        fps->fail(fmt::format("fps must be in (0, 1000], got {}", o.fps));
    }
    if (std::optional<JsonObjectReader> m = n.object("motion_blur", "options.motion_blur"))
      o.motionBlur = motionBlur(*m);
    n.reportUnread();
    return o;
  }

  // {"start": A, "end": B, "step": S}: whole frames; only `start` gives a still's frame.
  FrameRangeDesc frames(JsonObjectReader& n) const {
    FrameRangeDesc f;
    f.start = n.require("start").integer();
    f.end = f.start;
    std::optional<JsonNode> end = n.find("end");
    if (end && end->integer() < f.start)
      end->fail(fmt::format("end {} is before start {}", end->integer(), f.start));
    n.read("end", f.end, f.start, f.start + kMaxFrames - 1);
    f.endGiven = end.has_value();
    n.read("step", f.step, 1, kMaxFrames);
    n.reportUnread();
    return f;
  }

  MotionBlurDesc motionBlur(JsonObjectReader& n) const {
    MotionBlurDesc m;
    n.read("enabled", m.enabled);
    for (auto [key, out] :
         {std::pair{"shutter_open", &m.shutterOpen}, std::pair{"shutter_close", &m.shutterClose}}) {
      std::optional<JsonNode> node = n.find(key);
      if (!node) continue;
      *out = node->number();
      if (std::fabs(*out) > 1.f)
        node->fail(fmt::format("{} is {} frames from the frame: at most 1", key, *out));
    }
    n.read("steps", m.steps, 2, kMaxMotionSteps);
    n.reportUnread();
    if (m.shutterClose < m.shutterOpen)
      n.fail(
          fmt::format("shutter_close {} is before shutter_open {}", m.shutterClose, m.shutterOpen));
    return m;
  }

  CameraDesc camera(JsonObjectReader n) const {
    CameraDesc c;
    c.where = n.where();
    n.readChoice("projection", c.projection, {"perspective", "orthographic"});
    if (std::optional<JsonNode> fov = n.find("fov")) {
      c.fovDegrees = fov->number();
      if (!(c.fovDegrees > 0.f && c.fovDegrees < 180.f))
        fov->fail(fmt::format("fov must be between 0 and 180 degrees, got {}", c.fovDegrees));
    }
    readPositive(n, "ortho_height", c.orthoHeight);
    if (std::optional<JsonNode> matrix = n.find("matrix")) {
      for (const char* key : {"eye", "target", "up"})
        if (n.has(key))
          n.node()[key].fail("give either \"matrix\" or \"eye\"/\"target\"/\"up\", not both");
      c.cameraToWorld = readAffineMatrix(*matrix);
      n.reportUnread();
      return c;
    }
    n.read("eye", c.eye);
    n.read("target", c.target);
    readDirection(n, "up", c.up);
    n.reportUnread();  // before the checks between values: a misspelt "target" is the cause
    JsonNode at = n.node().has("target") ? n.node()["target"] : n.node();
    if (c.eye == c.target) at.fail("eye and target are the same point");
    if (cross(normalize(c.target - c.eye), normalize(c.up)).length() < 1e-6f)
      (n.node().has("up") ? n.node()["up"] : n.node())
          .fail("up is parallel to the view direction (eye -> target)");
    return c;
  }

  EnvironmentDesc environment(JsonObjectReader n) const {
    // Every key is accepted for every type, so `--set environment.type=...` just works.
    EnvironmentDesc e;
    e.where = n.where();
    n.readChoice("type", e.type, environmentTypes());
    n.read("color", e.color);
    if (std::optional<JsonNode> file = n.find("file"))
      e.file = readExistingFile(*file, refs_.directory);
    n.read("colorspace", e.colorSpace);
    n.read("intensity", e.intensity);
    n.read("rotation", e.rotationDegrees);
    n.reportUnread();
    if (e.type == "latlong" && e.file.empty())
      n.fail("a latlong environment needs \"file\" (a lat-long image)");
    return e;
  }

  // A light: its keys are the rows of its type's table (shading/light_type.h).
  LightDesc light(JsonObjectReader n) const {
    LightDesc l;
    l.where = n.where();
    l.name = n.require("name").name();
    l.type = n.require("type").choice(lights_.names());
    const LightType& type = *lights_.find(l.type);
    for (const std::vector<ParamDecl>* rows : {&lightCommonParams(), &type.params})
      for (const ParamDecl& d : *rows)
        if (std::optional<JsonNode> value = n.find(d.name))
          l.params[d.name] = readParamBinding(*value, d, refs_);
    std::vector<std::string> otherTypesKeys;
    for (const LightType* t : lights_.types())
      for (const ParamDecl& d : t->params) otherTypesKeys.push_back(d.name);
    reportTypedItemKeys(n, l.type, "light", otherTypesKeys);
    // The rules between values (penumbra within the cone, linear falloff, ...).
    LightInputs checked(l.name, l.where, type, l.params);
    return l;
  }

  ShaderDesc shader(JsonObjectReader n) const {
    ShaderDesc s;
    s.where = n.where();
    s.name = n.require("name").name();
    JsonNode type = n.require("type");
    std::optional<JsonNode> params = n.find("params");
    n.reportUnread();
    s.type = type.name();
    const ShaderType* t = registry_.find(s.type);
    if (!t) {
      const std::vector<std::string> known = registry_.names();
      type.fail(fmt::format(
          "unknown shader type \"{}\"{}", s.type,
          known.empty() ? " (no shader types are registered)" : didYouMean(s.type, known)));
    }
    if (params) s.params = readShaderParams(*params, *t, refs_);
    return s;
  }

  MaterialDesc material(JsonObjectReader n) const {
    MaterialDesc m;
    m.where = n.where();
    m.name = n.require("name").name();
    m.surface = readReference(n.require("surface"), refs_.shaders);
    if (std::optional<JsonNode> environment = n.find("environment"))
      m.environment = readReference(*environment, refs_.shaders);
    n.reportUnread();
    return m;
  }

  // An object: its keys and how they read are its type's row (scene/object_types.h).
  ObjectDesc object(JsonObjectReader n) const {
    ObjectDesc o;
    o.where = n.where();
    o.name = n.require("name").name();
    o.type = n.require("type").choice(objectTypeNames());
    const ObjectType& type = *findObjectType(o.type);
    type.read(n, refs_.directory, o);
    std::vector<std::string> otherTypesKeys;
    for (const ObjectType& t : objectTypes())
      otherTypesKeys.insert(otherTypesKeys.end(), t.keys.begin(), t.keys.end());
    reportTypedItemKeys(n, o.type, "object", otherTypesKeys);
    return o;
  }

  InstanceDesc instance(JsonObjectReader n) const {
    InstanceDesc i;
    i.where = n.where();
    i.name = n.require("name").name();
    i.object = readReference(n.require("object"), refs_.objects);
    if (std::optional<JsonNode> asset = n.find("asset")) i.asset = asset->name();
    if (std::optional<JsonObjectReader> t = n.object("transform", "a transform"))
      i.transform = transform(*t);
    if (std::optional<JsonNode> material = n.find("material"))
      i.material = readReference(*material, refs_.materials);
    n.read("label", i.label);
    if (std::optional<JsonNode> lights = n.find("lights")) {
      lights->expectArray("a list of light names");
      i.lights.emplace();
      for (size_t k = 0; k < lights->size(); ++k)
        i.lights->push_back(readReference((*lights)[k], refs_.lights));
    }
    n.reportUnread();
    return i;
  }

  // Scale, then rotate, then translate (row vectors: M = S * R * T), or a full matrix.
  Mat4 transform(JsonObjectReader& n) const {
    if (std::optional<JsonNode> matrix = n.find("matrix")) {
      for (const char* key : {"translate", "rotate", "scale"})
        if (n.has(key))
          n.node()[key].fail("give either \"matrix\" or translate/rotate/scale, not both");
      n.reportUnread();
      return readAffineMatrix(*matrix);
    }
    Mat4 scale, rotate, translate;
    if (std::optional<JsonNode> s = n.find("scale")) {
      if (!s->json().is_number() && !(s->json().is_array() && s->size() == 3))
        s->fail("expected a scale: a number or 3 numbers [x, y, z], got " + jsonExcerpt(s->json()));
      Vec3 v = s->json().is_number() ? Vec3(s->number()) : s->vec3();
      if (v.x == 0.f || v.y == 0.f || v.z == 0.f)
        s->fail("a zero scale makes the transform singular");
      scale.setScale(v);
    }
    if (std::optional<JsonNode> r = n.find("rotate")) {
      if (r->json().is_object()) {
        JsonObjectReader axisAngle(*r, "an axis-angle rotation");
        JsonNode axis = axisAngle.require("axis");
        JsonNode angle = axisAngle.require("angle");
        axisAngle.reportUnread();
        Vec3 v = axis.vec3();
        if (v.length() == 0.f) axis.fail("axis is a zero-length vector");
        rotate.setAxisAngle(normalize(v), radians(angle.number()));
      } else {
        if (!r->json().is_array())
          r->fail(
              "expected a rotation: [x, y, z] degrees or {\"axis\": [x, y, z], \"angle\": "
              "degrees}, got " +
              jsonExcerpt(r->json()));
        Vec3 degrees = r->vec3();
        rotate.setEulerAngles(Vec3(radians(degrees.x), radians(degrees.y), radians(degrees.z)));
      }
    }
    if (std::optional<JsonNode> t = n.find("translate")) translate.setTranslation(t->vec3());
    n.reportUnread();
    return scale * rotate * translate;
  }

  OutputDesc outputs(JsonObjectReader n, const std::vector<LightDesc>& lights) const {
    OutputDesc o;
    o.where = n.where();
    if (std::optional<JsonNode> exr = n.find("exr")) o.exr = exr->name();
    n.read("preview", o.preview);
    std::optional<JsonNode> passes = n.find("passes");
    if (passes) {
      o.passes = passes->names();
      if (o.passes.empty()) passes->fail("the list of passes is empty");
      for (size_t i = 1; i < o.passes.size(); ++i)
        if (std::find(o.passes.begin(), o.passes.begin() + static_cast<long>(i), o.passes[i]) !=
            o.passes.begin() + static_cast<long>(i))
          (*passes)[i].fail("pass \"" + o.passes[i] + "\" is listed twice");
      for (size_t i = 0; i < o.passes.size(); ++i)
        if (const std::string why = passNameProblem(o.passes[i]); !why.empty())
          (*passes)[i].fail(why);
    }
    if (std::optional<JsonNode> types = n.find("pixel_types")) {
      if (!types->json().is_object())
        types->fail("expected an object of pass: \"half\" | \"float\", got " +
                    jsonExcerpt(types->json()));
      for (const auto& item : types->json().items())
        o.pixelTypes[item.key()] = (*types)[item.key()].choice({"half", "float"}) == "half"
                                       ? PixelType::Half
                                       : PixelType::Float;
    }
    if (std::optional<JsonNode> compression = n.find("compression"))
      o.write.compression = compression->name();
    n.read("multipart", o.write.multipart);
    if (std::optional<JsonNode> depth = n.find("crypto_depth")) {
      o.cryptoDepth = depth->integer();
      if (o.cryptoDepth < 1 || o.cryptoDepth > 32)
        depth->fail(fmt::format(
            "crypto_depth {} is not between 1 and 32 (ranks per Cryptomatte pass)", o.cryptoDepth));
    }
    if (std::optional<JsonNode> groups = n.find("light_groups")) {
      // Lights without a group form the group "default" (docs/passes.md).
      std::vector<std::string> used;
      for (const LightDesc& l : lights) {
        const std::string group = l.group().empty() ? "default" : l.group();
        if (std::find(used.begin(), used.end(), group) == used.end()) used.push_back(group);
      }
      o.lightGroups = groups->names();
      for (size_t i = 0; i < o.lightGroups.size(); ++i)
        if (std::find(used.begin(), used.end(), o.lightGroups[i]) == used.end())
          (*groups)[i].fail(fmt::format(
              "no light is in group \"{}\"{}", o.lightGroups[i],
              used.empty() ? " (the scene has no lights)" : didYouMean(o.lightGroups[i], used)));
    }
    n.reportUnread();
    // The group of light-group passes is empty without groups: say so here, located,
    // rather than as an unknown pass whose list of valid names holds it.
    const bool grouped = !o.lightGroups.empty() ||
                         std::any_of(lights.begin(), lights.end(),
                                     [](const LightDesc& l) { return !l.group().empty(); });
    for (size_t i = 0; i < o.passes.size() && !grouped; ++i)
      if (o.passes[i] == "light_groups")
        (*passes)[i].fail(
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
