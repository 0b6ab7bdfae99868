// Builds a render light from its scene description.
#include "render/lights/light_factory.h"

#include <OpenImageIO/hash.h>
#include <fmt/core.h>

#include "io/color_manager.h"
#include "render/lights/light_types.h"

namespace pf {
namespace {

void requireSamples(const LightDesc& desc) {
  if (desc.samples < 1)
    throwLightError(desc, fmt::format("samples must be at least 1 (got {})", desc.samples));
}

std::unique_ptr<Light> makeByType(const LightDesc& desc, const LightCommon& common,
                                  const LightBuildContext& ctx) {
  const std::string& t = desc.type;
  if (t == "point") return makePointLight(desc, common);
  if (t == "spot") return makeSpotLight(desc, common);
  if (t == "directional") return makeDirectionalLight(desc, common);
  if (t == "rect" || t == "disc" || t == "sphere") {
    requireSamples(desc);
    if (t == "rect") return makeRectLight(desc, common);
    if (t == "disc") return makeDiscLight(desc, common);
    return makeSphereLight(desc, common);
  }
  if (t == "user") {
    if (desc.shader.empty()) throwLightError(desc, "a user light needs a `shader`");
    const Shader* shader = ctx.findShader ? ctx.findShader(desc.shader) : nullptr;
    if (!shader) throwLightError(desc, fmt::format("unknown shader '{}'", desc.shader));
    return makeUserLight(desc, common, *shader);
  }
  throwLightError(desc, fmt::format("unknown light type '{}' (point, spot, directional, rect, "
                                    "disc, sphere, user)",
                                    t));
}

}  // namespace

std::unique_ptr<Light> createLight(const LightDesc& desc, const LightBuildContext& ctx) {
  LightCommon common;
  Color c = ctx.color ? ctx.color->sceneColorToWorking(desc.color) : desc.color;
  common.color = Color(c.r * desc.intensity, c.g * desc.intensity, c.b * desc.intensity, 1.f);
  common.falloff = Falloff::fromDesc(desc);
  common.castsShadows = desc.shadows;
  // A fingerprint is fixed forever: sample patterns do not change between builds.
  common.sampleId = OIIO::farmhash::Fingerprint64(desc.name.data(), desc.name.size());
  std::unique_ptr<Light> light = makeByType(desc, common, ctx);
  light->setIdentity(desc.name, ctx.group);
  return light;
}

}  // namespace pf
