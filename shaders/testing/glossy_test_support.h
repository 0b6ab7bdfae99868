// Helpers for the glossy shader tests: small test-only shaders, a registry with
// them beside the built-in shaders, in-process renders of JSON scenes and
// pixel access. Test-only.
#pragma once

#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/render_job.h"
#include "render/scene_builder.h"
#include "scene/scene_parser.h"
#include "shaders/glossy_sampling.h"
#include "shaders/registry.h"
#include "shading/shading_context.h"

namespace pf::testing {

// Returns `color` (not decomposed: emission at camera hits).
class EmitColorShader final : public Shader {
 public:
  explicit EmitColorShader(const ShaderInputs& in) : color_(in.get("color")) {}
  Color eval(ShadingContext& ctx) const override { return color_.color(ctx); }

 private:
  Input color_;
};

// Returns the world position it shades, (P.x, P.y, P.z, 1): what a ray hit.
class PositionShader final : public Shader {
 public:
  Color eval(ShadingContext& ctx) const override {
    return Color(ctx.hit.P.x, ctx.hit.P.y, ctx.hit.P.z, 1.f);
  }
};

inline const ShaderType& emitColorType() {
  static const ShaderType type{"test_emit_color",
                               "test",
                               {colorParam("color", Color(1, 1, 1, 1), "")},
                               [](const ShaderInputs& in, const ShaderBuildContext&) {
                                 return std::unique_ptr<Shader>(new EmitColorShader(in));
                               }};
  return type;
}

inline const ShaderType& positionType() {
  static const ShaderType type{
      "test_position", "test", {}, [](const ShaderInputs&, const ShaderBuildContext&) {
        return std::unique_ptr<Shader>(new PositionShader());
      }};
  return type;
}

// mib_glossy_reflection / mib_glossy_refraction with independent random
// samples in place of the QMC pattern (same tables, same code otherwise).
inline const ShaderType& independentReflectionType() {
  static const ShaderType type{"test_glossy_reflection_independent", "test",
                               builtinShaders().find("mib_glossy_reflection")->params,
                               [](const ShaderInputs& in, const ShaderBuildContext&) {
                                 return createGlossyReflection(in, GlossyPattern::Independent);
                               }};
  return type;
}

inline const ShaderRegistry& glossyTestShaders() {
  static const ShaderRegistry registry([] {
    std::vector<const ShaderType*> types = builtinShaders().types();
    types.insert(types.end(), {&emitColorType(), &positionType(), &independentReflectionType()});
    return types;
  }());
  return registry;
}

// Scenes with images convert them into a texture cache under $XDG_CACHE_HOME:
// point it at the temp directory so tests never write elsewhere.
inline void useTemporaryTextureCache() {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "pf-glossy-test-cache";
  setenv("XDG_CACHE_HOME", dir.c_str(), 1);
}

inline SceneDesc parseTestScene(const std::string& json, const std::string& directory = ".") {
  return parseSceneText(json, "glossy-test.json", directory, {}, glossyTestShaders(),
                        builtinLights());
}

inline RenderJobResult renderTestScene(const SceneDesc& desc, int threads = 2) {
  BuiltScene built = buildScene(desc, glossyTestShaders());
  return renderBuiltScene(desc, built, RenderJobOptions{std::nullopt, threads, false, false});
}

inline RenderJobResult renderTestScene(const std::string& json) {
  return renderTestScene(parseTestScene(json));
}

inline const ImageLayer& layerNamed(const RenderImage& image, const std::string& name) {
  for (const ImageLayer& l : image.layers)
    if (l.name == name) return l;
  throw std::runtime_error("no layer " + name);
}

// RGB (alpha 0 for three-channel layers) of pixel (x, y) of the data window.
inline Color pixelOf(const RenderImage& image, const std::string& layer, int x, int y) {
  const ImageLayer& l = layerNamed(image, layer);
  size_t nc = l.channels.size();
  size_t i = (static_cast<size_t>(y) * image.dataWindow.width() + x) * nc;
  return Color(l.pixels[i], nc > 1 ? l.pixels[i + 1] : 0.f, nc > 2 ? l.pixels[i + 2] : 0.f,
               nc > 3 ? l.pixels[i + 3] : 0.f);
}

}  // namespace pf::testing
