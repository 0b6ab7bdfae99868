// SceneDesc (plain data) -> RenderScene (Embree, shader nodes, lights).
#include "render/scene_builder.h"

#include <fmt/core.h>
#include <fmt/ranges.h>

#include <functional>
#include <map>

#include "core/hash.h"
#include "core/json_source.h"
#include "io/texture_cache.h"
#include "render/environment.h"
#include "render/lights/light_factory.h"
#include "render/object_builders.h"

namespace pf {
namespace {

// Colors in MTL and glTF files are linear with Rec.709 primaries; glTF colour textures are
// sRGB-encoded.
constexpr const char* kLinearRec709 = "Linear Rec.709 (sRGB)";
constexpr const char* kSrgbTexture = "sRGB - Texture";
// The Fresnel ior of a fully metallic glTF material: reflectance 0.92 at normal incidence.
constexpr float kMetalIor = 50.f;
// The smallest Beckmann slope a glTF roughness maps to (roughness 0 is a mirror, which a
// highlight lobe cannot draw).
constexpr float kMinBeckmannSlope = 0.01f;

// One instance's transforms for a frame: at the data time, over the shutter (only when they
// differ), a frame later and earlier.
struct InstanceFrame {
  Mat4 now;
  std::vector<Mat4> shutter;
  std::optional<Mat4> next, previous;
};

InstanceFrame instanceFrame(const FrameMotion& m, size_t i) {
  InstanceFrame f;
  f.now = m.now.instances.at(i);
  bool moves = false;
  for (const MotionSample& s : m.shutter) moves = moves || s.instances.at(i) != f.now;
  if (moves)
    for (const MotionSample& s : m.shutter) f.shutter.push_back(s.instances.at(i));
  if (m.next) f.next = m.next->instances.at(i);
  if (m.previous) f.previous = m.previous->instances.at(i);
  return f;
}

}  // namespace

class ShotBuilder::Impl {
 public:
  explicit Impl(const ShaderRegistry& registry) : registry_(registry) {}

  BuiltScene build(const SceneDesc& desc, const FrameMotion& motion) {
    desc_ = &desc;
    BuiltScene out;
    out.color = ColorManager::load(desc.options.color);
    color_ = out.color.get();
    out.scene = std::make_unique<RenderScene>(
        desc.options, Camera(motion.now.camera, desc.options.width, desc.options.height));
    scene_ = out.scene.get();

    for (size_t i = 0; i < desc.lights.size(); ++i) lightIndex_[desc.lights[i].name] = int(i);
    // Textures are converted to the working space once, at build time; the
    // cache must outlive the shaders that look them up.
    textures_ = std::make_shared<TextureCache>(*color_);
    scene_->setTextureCache(textures_);

    buildObjects(out.triangles);
    buildShading();
    buildInstances(motion);
    setCamera(motion);
    scene_->commit();
    return out;
  }

  void update(BuiltScene& built, const SceneDesc& desc, const FrameMotion& motion, bool shading) {
    desc_ = &desc;
    color_ = built.color.get();
    scene_ = built.scene.get();
    if (shading) {
      scene_->clearShading();
      shaders_.clear();
      buildShading();
    }
    for (size_t i = 0; i < desc.instances.size(); ++i) {
      InstanceFrame f = instanceFrame(motion, i);
      const RenderInstance& before = scene_->instances()[i];
      if (f.now == before.objectToWorld && f.shutter == before.shutter && f.next == before.next &&
          f.previous == before.previous)
        continue;  // a static instance keeps its Embree geometry untouched
      scene_->setInstanceMotion(static_cast<int>(i), std::move(f.shutter), f.now, f.next,
                                f.previous);
    }
    setCamera(motion);
    scene_->commit();
  }

 private:
  // Shader nodes, lights, the camera environment and every material, in the order that
  // gives materials their indices (the material_id pass): the scene's, the objects' OBJ
  // materials, then the default.
  void buildShading() {
    buildContext_ = ShaderBuildContext{};
    buildContext_.sceneDirectory = desc_->directory;
    buildContext_.color = color_;
    buildContext_.lightCount = static_cast<int>(desc_->lights.size());
    buildContext_.textures = textures_.get();
    buildShaders();
    buildLights();
    scene_->setCameraEnvironment(scene_->addShader(
        makeEnvironmentShader(desc_->environment, *color_, desc_->directory, textures_.get())));
    buildMaterials();
    buildObjectMaterials();
    if (defaultMaterial_ >= 0) {
      defaultMaterial_ = -1;
      defaultMaterial();
    }
  }

  void setCamera(const FrameMotion& motion) {
    const OptionsDesc& o = desc_->options;
    auto camera = [&](const MotionSample& s) { return Camera(s.camera, o.width, o.height); };
    std::vector<Camera> shutter;
    bool moves = false;
    for (const MotionSample& s : motion.shutter)
      moves = moves || !sameCamera(s.camera, motion.now.camera);
    if (moves)
      for (const MotionSample& s : motion.shutter) shutter.push_back(camera(s));
    std::optional<Camera> next, previous;
    if (motion.next) next = camera(*motion.next);
    if (motion.previous) previous = camera(*motion.previous);
    scene_->setCamera(camera(motion.now), std::move(shutter), std::move(next), std::move(previous));
  }

  static bool sameCamera(const CameraDesc& a, const CameraDesc& b) {
    return a.projection == b.projection && a.eye == b.eye && a.target == b.target && a.up == b.up &&
           a.fovDegrees == b.fovDegrees && a.orthoHeight == b.orthoHeight &&
           a.cameraToWorld == b.cameraToWorld;
  }

  // Shader nodes in dependency order (the parser has rejected cycles).
  void buildShaders() {
    std::map<std::string, const ShaderDesc*> byName;
    for (const ShaderDesc& s : desc_->shaders) byName[s.name] = &s;
    std::function<const Shader*(const ShaderDesc&)> build = [&](const ShaderDesc& s) {
      auto it = shaders_.find(s.name);
      if (it != shaders_.end()) return it->second;
      const ShaderType* type = registry_.find(s.type);
      if (!type) throw InputError(s.where, "unknown shader type '" + s.type + "'");
      std::vector<Input> inputs;
      for (const ParamDecl& decl : type->params) {
        Input in;
        in.value = decl.defaultValue;
        auto b = s.params.find(decl.name);
        if (b != s.params.end()) {
          in.isSet = true;
          if (!b->second.connection.empty()) {
            auto dep = byName.find(b->second.connection);
            if (dep == byName.end())
              throw InputError(b->second.where,
                               "unknown shader node '" + b->second.connection + "'");
            in.link = build(*dep->second);
          } else {
            in.value = b->second.value;
            convertSceneColors(in.value);
          }
          for (const std::string& light : in.value.lights) {
            auto li = lightIndex_.find(light);
            if (li == lightIndex_.end())
              throw InputError(b->second.where, "unknown light '" + light + "'");
            in.lightIndices.push_back(li->second);
          }
        }
        inputs.push_back(std::move(in));
      }
      std::unique_ptr<Shader> shader;
      try {
        shader = type->create(ShaderInputs(s.name, type->params, std::move(inputs)), buildContext_);
      } catch (const InputError& e) {
        throw InputError(s.where, std::string("shader '") + s.name + "': " + e.what());
      }
      shader->setIdentity(s.name, shaderNodeIdOf(s.name));
      const Shader* built = scene_->addShader(std::move(shader));
      shaders_[s.name] = built;
      return built;
    };
    for (const ShaderDesc& s : desc_->shaders) build(s);
  }

  void convertSceneColors(ParamValue& v) const {
    if (v.type == ParamType::Color) v.color = color_->sceneColorToWorking(v.color);
    for (Color& c : v.colors) c = color_->sceneColorToWorking(c);
  }

  void buildLights();

  const Shader* shaderNamed(const std::string& name) const {
    auto it = shaders_.find(name);
    return it == shaders_.end() ? nullptr : it->second;
  }

  // A generated mib_illum_phong (OBJ materials and the default material).
  const Shader* makePhong(const std::string& name, const Color& ambient, const Color& diffuse,
                          const Color& specular, float exponent) {
    const ShaderType* type = registry_.find("mib_illum_phong");
    if (!type) throw RuntimeError("built-in shader mib_illum_phong is missing");
    std::vector<Input> inputs = literalInputs(
        type->params,
        {{"ambient", ParamValue::ofColor(ambient.r, ambient.g, ambient.b, ambient.a)},
         {"diffuse", ParamValue::ofColor(diffuse.r, diffuse.g, diffuse.b, diffuse.a)},
         {"specular", ParamValue::ofColor(specular.r, specular.g, specular.b, specular.a)},
         {"exponent", ParamValue::ofScalar(exponent)},
         {"mode", ParamValue::ofInteger(4)}});  // the instance's (or every) light
    auto shader = type->create(ShaderInputs(name, type->params, std::move(inputs)), buildContext_);
    shader->setIdentity(name, shaderNodeIdOf(name));
    return scene_->addShader(std::move(shader));
  }

  // A generated passforge_emitter glowing `emission` over `base` (MTL Ke).
  const Shader* makeEmitter(const std::string& name, const Color& emission, const Shader* base) {
    const ShaderType* type = registry_.find("passforge_emitter");
    if (!type) return base;  // a registry without it (a test's) renders no glow
    std::vector<Input> inputs = literalInputs(
        type->params,
        {{"emission", ParamValue::ofColor(emission.r, emission.g, emission.b, emission.a)}});
    for (size_t k = 0; k < type->params.size(); ++k)
      if (type->params[k].name == "base") inputs[k].link = base;
    auto shader = type->create(ShaderInputs(name, type->params, std::move(inputs)), buildContext_);
    shader->setIdentity(name, shaderNodeIdOf(name));
    return scene_->addShader(std::move(shader));
  }

  void buildMaterials() {
    for (const MaterialDesc& m : desc_->materials) {
      RenderMaterial rm{m.name, shaderNamed(m.surface), shaderNamed(m.environment)};
      if (!rm.surface) throw InputError(m.where, "unknown surface shader '" + m.surface + "'");
      materialIndex_[m.name] = scene_->addMaterial(rm);
    }
  }

  int defaultMaterial() {
    if (defaultMaterial_ < 0) {
      const Shader* phong = makePhong("passforge_default", Color(0, 0, 0, 1),
                                      Color(0.7f, 0.7f, 0.7f, 1.f), Color(0, 0, 0, 1), 10.f);
      defaultMaterial_ = scene_->addMaterial(RenderMaterial{"passforge_default", phong, nullptr});
    }
    return defaultMaterial_;
  }

  // Geometry once per shot: objects keep their BVHs from frame to frame.
  void buildObjects(size_t& triangles) {
    ObjectBuildContext context;
    context.sceneDirectory = desc_->directory;
    for (const ObjectDesc& o : desc_->objects) {
      auto g = std::make_unique<Geometry>();
      objectBuilderFor(o).build(o, context, *g);
      triangles += g->kind == Geometry::Kind::Mesh ? g->mesh.triangleCount() : 0;
      objectIndex_[o.name] = scene_->addObject(std::move(g));
    }
  }

  // A material per OBJ/MTL or glTF material of each object (docs/scene-format.md).
  void buildObjectMaterials() {
    const auto toWorking = color_->toWorking(kLinearRec709);  // MTL and glTF colours
    objectMaterials_.clear();
    for (size_t k = 0; k < desc_->objects.size(); ++k) {
      std::vector<int> mats;
      for (const MeshMaterial& mm : scene_->object(static_cast<int>(k)).mesh.materials) {
        const ObjMaterial* obj = std::get_if<ObjMaterial>(&mm);
        const std::string name =
            desc_->objects[k].name + "/" + (obj ? obj->name : std::get<GltfMaterial>(mm).name);
        const Shader* surface = obj ? makeMtlSurface(name, *obj, *toWorking)
                                    : makeGltfSurface(name, std::get<GltfMaterial>(mm), *toWorking);
        mats.push_back(scene_->addMaterial(RenderMaterial{name, surface, nullptr}));
      }
      objectMaterials_.push_back(std::move(mats));
    }
  }

  // MTL: mib_illum_phong from Ka, Kd, Ks, Ns; Ke glows through passforge_emitter.
  const Shader* makeMtlSurface(const std::string& name, const ObjMaterial& om,
                               const ColorConversion& toWorking) {
    const Shader* surface =
        makePhong(name, toWorking.apply(om.ambient), toWorking.apply(om.diffuse),
                  toWorking.apply(om.specular), om.exponent);
    if (!om.emission.isBlack())
      surface = makeEmitter(name + "/Ke", toWorking.apply(om.emission), surface);
    return surface;
  }

  // glTF pbrMetallicRoughness onto mib_illum_cooktorr, the rule in docs/scene-format.md:
  // diffuse = base colour x (1 - metallic), through texture_lookup when textured;
  // specular = specular colour blended to the base colour by metallic; Beckmann slope
  // m = roughness^2 (GGX alpha); ior raised towards kMetalIor by metallic; emission glows.
  const Shader* makeGltfSurface(const std::string& name, const GltfMaterial& g,
                                const ColorConversion& toWorking) {
    const Color base = toWorking.apply(g.baseColor);
    const float dielectric = 1.f - g.metallic;
    const Color diffuse(base.r * dielectric, base.g * dielectric, base.b * dielectric, 1.f);
    const Color spec = toWorking.apply(g.specularColor);
    auto mix = [&](float a, float b) { return a + (b - a) * g.metallic; };
    const Color specular(mix(spec.r, base.r), mix(spec.g, base.g), mix(spec.b, base.b), 1.f);
    const float ior = mix(g.ior, kMetalIor);
    const float slope = std::max(g.roughness * g.roughness, kMinBeckmannSlope);

    const ShaderType* type = registry_.find("mib_illum_cooktorr");
    if (!type) throw RuntimeError("built-in shader mib_illum_cooktorr is missing");
    std::vector<Input> inputs = literalInputs(
        type->params, {{"diffuse", ParamValue::ofColor(diffuse.r, diffuse.g, diffuse.b, 1.f)},
                       {"specular", ParamValue::ofColor(specular.r, specular.g, specular.b, 1.f)},
                       {"roughness", ParamValue::ofScalar(slope)},
                       {"ior", ParamValue::ofColor(ior, ior, ior, 1.f)},
                       {"mode", ParamValue::ofInteger(4)}});  // the instance's (or every) light
    if (!g.baseColorTexture.empty()) {
      const Shader* texture = makeBaseColorTexture(name + "/baseColor", g, diffuse);
      for (size_t k = 0; k < type->params.size(); ++k)
        if (type->params[k].name == "diffuse") inputs[k].link = texture;
    }
    auto shader = type->create(ShaderInputs(name, type->params, std::move(inputs)), buildContext_);
    shader->setIdentity(name, shaderNodeIdOf(name));
    const Shader* surface = scene_->addShader(std::move(shader));
    if (!g.emission.isBlack())
      surface = makeEmitter(name + "/emissive", toWorking.apply(g.emission), surface);
    return surface;
  }

  // The base colour texture (sRGB) times the factor, as a texture_lookup node.
  const Shader* makeBaseColorTexture(const std::string& name, const GltfMaterial& g,
                                     const Color& gain) {
    const ShaderType* type = registry_.find("texture_lookup");
    if (!type) throw RuntimeError("built-in shader texture_lookup is missing");
    const std::string file =
        g.baseColorTexture.bytes
            ? textures_->storeEmbedded(*g.baseColorTexture.bytes, g.baseColorTexture.extension)
            : g.baseColorTexture.file;
    auto text = [](const std::string& value, ParamType type = ParamType::String) {
      ParamValue v;
      v.type = type;
      v.string = value;
      return v;
    };
    std::vector<Input> inputs =
        literalInputs(type->params, {{"file", text(file, ParamType::File)},
                                     {"colorspace", text(kSrgbTexture)},
                                     {"gain", ParamValue::ofColor(gain.r, gain.g, gain.b, 1.f)}});
    std::unique_ptr<Shader> shader;
    try {
      shader = type->create(ShaderInputs(name, type->params, std::move(inputs)), buildContext_);
    } catch (const InputError& e) {
      throw InputError(
          fmt::format("glTF material {}: {}", jsonExcerpt(nlohmann::json(name)), e.what()));
    }
    shader->setIdentity(name, shaderNodeIdOf(name));
    return scene_->addShader(std::move(shader));
  }

  void buildInstances(const FrameMotion& motion) {
    for (size_t k = 0; k < desc_->instances.size(); ++k) {
      const InstanceDesc& i = desc_->instances[k];
      auto obj = objectIndex_.find(i.object);
      if (obj == objectIndex_.end()) throw InputError(i.where, "unknown object '" + i.object + "'");
      InstanceFrame f = instanceFrame(motion, k);
      RenderInstance ri;
      ri.name = i.name;
      ri.asset = i.asset.empty() ? i.object : i.asset;
      ri.object = obj->second;
      ri.objectToWorld = f.now;
      ri.shutter = std::move(f.shutter);
      ri.next = f.next;
      ri.previous = f.previous;
      ri.label = i.label;
      ri.keyed = k < motion.keyedInstances.size() && motion.keyedInstances[k];
      if (!i.material.empty()) {
        auto m = materialIndex_.find(i.material);
        if (m == materialIndex_.end())
          throw InputError(i.where, "unknown material '" + i.material + "'");
        ri.material = m->second;
      }
      ri.slotMaterials = objectMaterials_[static_cast<size_t>(obj->second)];
      if (ri.material < 0) ri.defaultMaterial = defaultMaterial();
      if (i.lights)
        for (const std::string& l : *i.lights) {
          auto li = lightIndex_.find(l);
          if (li == lightIndex_.end()) throw InputError(i.where, "unknown light '" + l + "'");
          ri.lights.push_back(li->second);
        }
      scene_->addInstance(std::move(ri));
    }
  }

  const SceneDesc* desc_ = nullptr;
  const ShaderRegistry& registry_;
  const ColorManager* color_ = nullptr;
  RenderScene* scene_ = nullptr;
  std::shared_ptr<TextureCache> textures_;
  ShaderBuildContext buildContext_;
  std::map<std::string, const Shader*> shaders_;
  std::map<std::string, int> lightIndex_;
  std::map<std::string, int> materialIndex_;
  std::map<std::string, int> objectIndex_;
  std::vector<std::vector<int>> objectMaterials_;  // per object: its OBJ materials' indices
  int defaultMaterial_ = -1;
};

void ShotBuilder::Impl::buildLights() {
  std::vector<std::string> groups = lightGroupNames(*desc_);
  LightBuildContext ctx;
  ctx.color = color_;
  ctx.findShader = [this](const std::string& name) { return shaderNamed(name); };
  for (const LightDesc& l : desc_->lights) {
    std::string group = l.group().empty() ? "default" : l.group();
    auto it = std::find(groups.begin(), groups.end(), group);
    ctx.group = it == groups.end() ? -1 : static_cast<int>(it - groups.begin());
    scene_->addLight(createLight(l, ctx));
  }
  scene_->setLightGroups(std::move(groups));
}

uint64_t shaderNodeIdOf(const std::string& name) {
  return mixBits(hashBytes(name) ^ 0x6a09e667f3bcc908ull);
}

std::vector<std::string> lightGroupNames(const SceneDesc& desc) {
  if (!desc.outputs.lightGroups.empty()) return desc.outputs.lightGroups;
  std::vector<std::string> groups;
  bool ungrouped = false;
  for (const LightDesc& l : desc.lights) {
    const std::string group = l.group();
    if (group.empty())
      ungrouped = true;
    else if (std::find(groups.begin(), groups.end(), group) == groups.end())
      groups.push_back(group);
  }
  if (!groups.empty() && ungrouped) groups.push_back("default");
  return groups;
}

BuiltScene buildScene(const SceneDesc& desc, const ShaderRegistry& shaders) {
  return ShotBuilder(shaders).build(desc, stillMotion(desc));
}

ShotBuilder::ShotBuilder(const ShaderRegistry& shaders) : impl_(std::make_unique<Impl>(shaders)) {}
ShotBuilder::~ShotBuilder() = default;

BuiltScene ShotBuilder::build(const SceneDesc& desc, const FrameMotion& motion) {
  return impl_->build(desc, motion);
}

void ShotBuilder::update(BuiltScene& built, const SceneDesc& desc, const FrameMotion& motion,
                         bool shading) {
  impl_->update(built, desc, motion, shading);
}

}  // namespace pf
