// Builds a render light from its scene description through its type's table.
#include "render/lights/light_factory.h"

#include <OpenImageIO/hash.h>
#include <fmt/core.h>
#include <fmt/ranges.h>

#include "core/json_source.h"
#include "io/color_manager.h"
#include "render/lights/light_registry.h"

namespace pf {

std::unique_ptr<Light> createLight(const LightDesc& desc, const LightBuildContext& ctx) {
  const LightRegistry& registry = ctx.types ? *ctx.types : builtinLights();
  const LightType* type = registry.find(desc.type);
  if (!type)
    throw InputError(
        desc.where,
        fmt::format("light '{}': unknown light type '{}'{} ({})", desc.name, desc.type,
                    didYouMean(desc.type, registry.names()), fmt::join(registry.names(), ", ")));
  const LightInputs inputs(desc.name, desc.where, *type, desc.params);
  LightBuild build;
  const Color written = inputs.color("color");
  const Color c = ctx.color ? ctx.color->sceneColorToWorking(written) : written;
  const float intensity = inputs.scalar("intensity");
  build.common.color = Color(c.r * intensity, c.g * intensity, c.b * intensity, 1.f);
  build.common.falloff = Falloff::fromInputs(inputs);
  build.common.castsShadows = inputs.boolean("shadows");
  // A fingerprint is fixed forever: sample patterns do not change between builds.
  build.common.sampleId = OIIO::farmhash::Fingerprint64(desc.name.data(), desc.name.size());
  build.findShader = ctx.findShader;
  std::unique_ptr<Light> light = type->create(inputs, build);
  light->setIdentity(desc.name, ctx.group);
  return light;
}

}  // namespace pf
