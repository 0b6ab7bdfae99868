// passforge_environment: the scene environment (none, constant, lat-long image)
// as a shader node, for the `environment` parameters of shaders and for
// materials. One implementation with the scene's `environment` section
// (render/environment.h); it is evaluated along ctx.hit.I.
#include <fmt/core.h>

#include "core/error.h"
#include "render/environment.h"
#include "scene/scene_desc.h"
#include "shading/shader.h"

namespace pf {
namespace {

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext& build) {
  const std::string& node = inputs.nodeName();
  EnvironmentDesc desc;
  desc.type = inputs.get("type").value.string;
  desc.color = inputs.get("color").value.color;  // converted to the working space by the builder
  desc.file = inputs.get("file").value.string;
  desc.colorSpace = inputs.get("colorspace").value.string;
  desc.intensity = inputs.get("intensity").value.scalar;
  desc.rotationDegrees = inputs.get("rotation").value.scalar;
  if (desc.type == "latlong" && desc.file.empty())
    throw InputError(fmt::format("shader '{}': a latlong environment needs `file`", node));
  try {
    return makeWorkingSpaceEnvironment(desc, build.sceneDirectory, build.textures);
  } catch (const InputError& e) {
    throw InputError(fmt::format("shader '{}': {}", node, e.what()));
  }
}

}  // namespace

const ShaderType& passforgeEnvironmentType() {
  static const ShaderType type{
      "passforge_environment",
      "An environment (none, constant color or lat-long HDR image) as a shader node.",
      {
          choiceParam("type", "none", environmentTypes(),
                      "none (black, alpha 0), constant (`color`) or latlong (the image `file`)."),
          colorParam("color", Color(0.f, 0.f, 0.f, 0.f), "constant: the color."),
          fileParam("file",
                    "latlong: a lat-long (equirectangular) image; relative to the scene file."),
          stringParam("colorspace", "",
                      "Color space of the image; \"\" = the config's file rules, \"raw\" = none."),
          scalarParam("intensity", 1.f, "Multiplier."),
          scalarParam("rotation", 0.f,
                      "Degrees about +Y (right-handed): 90 turns the image center from -Z to -X."),
      },
      create,
  };
  return type;
}

}  // namespace pf
