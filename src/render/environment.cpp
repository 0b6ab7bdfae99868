// What rays that leave the scene see: none, a constant or a lat-long map.
#include "render/environment.h"

#include <filesystem>

#include "core/error.h"
#include "io/color_manager.h"
#include "io/texture_cache.h"
#include "render/latlong_environment.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class ConstantEnvironment : public Shader {
 public:
  explicit ConstantEnvironment(Color c) : color_(c) {}
  Color eval(ShadingContext&) const override { return color_; }

 private:
  Color color_;
};

std::unique_ptr<Shader> latLong(const EnvironmentDesc& desc, const std::string& sceneDirectory,
                                TextureCache* textures) {
  if (!textures)
    throw RuntimeError("latlong environment '" + desc.file + "': no texture cache to load it");
  std::filesystem::path path(desc.file);
  if (path.is_relative() && !sceneDirectory.empty())
    path = std::filesystem::path(sceneDirectory) / path;
  std::shared_ptr<const RgbImage> image;
  try {
    const int handle = textures->acquire(path.lexically_normal().string(), desc.colorSpace, false);
    image = textures->finestLevelRgb(handle);  // one copy per file, shared by its shaders
  } catch (const InputError& e) {
    throw InputError(desc.where, std::string("latlong environment: ") + e.what());
  }
  return makeLatLongEnvironment(std::move(image), desc.intensity, desc.rotationDegrees);
}

std::unique_ptr<Shader> build(const EnvironmentDesc& desc, const Color& workingColor,
                              const std::string& sceneDirectory, TextureCache* textures) {
  std::unique_ptr<Shader> env;
  if (desc.type == "none") {
    env = std::make_unique<ConstantEnvironment>(Color(0.f, 0.f, 0.f, 0.f));
  } else if (desc.type == "constant") {
    Color c = workingColor * desc.intensity;
    c.a = 1.f;
    env = std::make_unique<ConstantEnvironment>(c);
  } else if (desc.type == "latlong") {
    env = latLong(desc, sceneDirectory, textures);
  } else {
    throw InputError(desc.where, "environment type '" + desc.type +
                                     "' is not available (none, constant, latlong)");
  }
  env->setIdentity("environment", 0x656e76ull);
  return env;
}

}  // namespace

std::unique_ptr<Shader> makeEnvironmentShader(const EnvironmentDesc& desc,
                                              const ColorManager& color,
                                              const std::string& sceneDirectory,
                                              TextureCache* textures) {
  return build(desc, color.sceneColorToWorking(desc.color), sceneDirectory, textures);
}

std::unique_ptr<Shader> makeWorkingSpaceEnvironment(const EnvironmentDesc& desc,
                                                    const std::string& sceneDirectory,
                                                    TextureCache* textures) {
  return build(desc, desc.color, sceneDirectory, textures);
}

}  // namespace pf
