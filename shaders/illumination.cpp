// What the six mib_illum_* shaders share: parameter rows, light loop, ambient term.
#include "shaders/illumination.h"

#include <fmt/core.h>

#include <algorithm>
#include <numeric>

#include "core/error.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

// Terms carry no alpha: only the shader result has one (1 for illumination).
Color rgbOnly(const Color& c) {
  return Color(c.r, c.g, c.b, 0.f);
}

Vec3 perpendicularTo(const Vec3& n, const Vec3& v) {
  return v - n * dot(n, v);
}

// v made perpendicular to n and normalized, or zero when v is (nearly) along n.
Vec3 tangentPart(const Vec3& n, const Vec3& v) {
  float len = length(v);
  if (len <= 0.f) return Vec3(0.f);
  Vec3 t = perpendicularTo(n, v);
  return length(t) > 1e-4f * len ? normalize(t) : Vec3(0.f);
}

}  // namespace

LightSelection::LightSelection(int mode, std::vector<int> listed, int lightCount,
                               const std::string& nodeName)
    : mode_(static_cast<LightListMode>(mode)), listed_(std::move(listed)) {
  if (mode != 0 && mode != 1 && mode != 2 && mode != 4)
    throw InputError(
        fmt::format("shader '{}': mode {} is not a light-list mode (0, 1, 2, 4)", nodeName, mode));
  isListed_.assign(static_cast<size_t>(std::max(lightCount, 0)), 0);
  for (int i : listed_)
    if (i >= 0 && i < lightCount) isListed_[static_cast<size_t>(i)] = 1;
  allLights_.resize(isListed_.size());
  std::iota(allLights_.begin(), allLights_.end(), 0);
}

const std::vector<int>& LightSelection::candidates(const std::vector<int>& instanceLights) const {
  if (mode_ == LightListMode::Explicit) return listed_;
  return instanceLights.empty() ? allLights_ : instanceLights;
}

bool LightSelection::uses(int lightIndex) const {
  bool listed = lightIndex >= 0 && lightIndex < static_cast<int>(isListed_.size()) &&
                isListed_[static_cast<size_t>(lightIndex)];
  switch (mode_) {
    case LightListMode::Inclusive:
      return listed;
    case LightListMode::Exclusive:
      return !listed;
    case LightListMode::Explicit:
    case LightListMode::Global:
      return true;
  }
  return true;
}

std::vector<ParamDecl> illuminationLeadingParams() {
  Color zero(0.f, 0.f, 0.f, 0.f);
  return {
      colorParam("ambience", zero,
                 "Multiplier of `ambient`, so ambient and diffuse can share "
                 "one texture with a darker ambient share."),
      colorParam("ambient", zero, "Constant color added once (the `ambient` pass)."),
      colorParam("diffuse", zero, "Lambertian color, weighted per light by dot(N, L)."),
  };
}

std::vector<ParamDecl> illuminationTrailingParams() {
  return {
      integerParam("mode", 0,
                   "Light-list mode: 0 the `lights` only, 1 the instance lights "
                   "that are in `lights`, 2 those that are not, 4 all instance "
                   "lights (`lights` ignored). Instances without a light list "
                   "use every light."),
      lightArrayParam("lights", "Light names the mode refers to."),
  };
}

std::vector<ParamDecl> illuminationParams(std::vector<ParamDecl> modelParams) {
  std::vector<ParamDecl> all = illuminationLeadingParams();
  for (ParamDecl& d : modelParams) all.push_back(std::move(d));
  for (ParamDecl& d : illuminationTrailingParams()) all.push_back(std::move(d));
  return all;
}

IlluminationShader::IlluminationShader(const ShaderInputs& inputs, const ShaderBuildContext& build)
    : ambience_(inputs.get("ambience")),
      ambient_(inputs.get("ambient")),
      diffuse_(inputs.get("diffuse")),
      lights_(inputs.get("mode").integer(), inputs.get("lights").lightIndices, build.lightCount,
              inputs.nodeName()) {}

Color IlluminationShader::illuminate(ShadingContext& ctx, const SpecularLobe* lobe) const {
  const SurfacePoint& hit = ctx.hit;
  const Color ambient = rgbOnly(ambience_.color(ctx) * ambient_.color(ctx));
  const Color diffuseColor = rgbOnly(diffuse_.color(ctx));

  const std::vector<const Light*>& sceneLights = ctx.scene().lights();
  const int lightCount = static_cast<int>(sceneLights.size());
  LobeGeometry g;
  g.N = hit.N;
  g.V = -hit.I;
  g.dotNV = dot(g.N, g.V);

  Color diffuseSum, specularSum;
  for (int index : lights_.candidates(ctx.scene().instanceLights(hit.instance))) {
    if (index < 0 || index >= lightCount || !lights_.uses(index)) continue;
    const Light& light = *sceneLights[static_cast<size_t>(index)];
    const int samples = light.sampleCount();
    Color diffuse, specular;
    for (int first = 0; first < samples; first += Light::kSampleBatch) {
      const int count = std::min(Light::kSampleBatch, samples - first);
      LightSample batch[Light::kSampleBatch];
      bool lit[Light::kSampleBatch];
      light.sampleBatch(ctx, first, count, batch, lit);
      for (int k = 0; k < count; ++k) {
        const LightSample& ls = batch[k];
        if (!lit[k] || ls.dotNL <= 0.f) continue;
        const Color lc = rgbOnly(ls.color);
        diffuse += diffuseColor * lc * ls.dotNL;
        if (lobe) {
          g.L = ls.direction;
          g.dotNL = ls.dotNL;
          specular += rgbOnly(lobe->eval(g)) * lc;
        }
      }
    }
    if (samples > 1) {
      diffuse = diffuse / static_cast<float>(samples);
      specular = specular / static_cast<float>(samples);
    }
    diffuseSum += diffuse;
    specularSum += specular;
    ctx.addGroupTerm(Term::Diffuse, light.group(), diffuse);
    ctx.addGroupTerm(Term::Specular, light.group(), specular);
  }
  // Final gathering: one diffuse bounce, `irradiance * diffuse` (indirect pass).
  Color indirect;
  if (ctx.scene().finalGatherEnabled()) {
    const FinalGatherResult fg = ctx.finalGather();
    if (fg.valid) indirect = rgbOnly(fg.irradiance * diffuseColor);
  }

  ctx.addTerm(Term::Ambient, ambient);
  ctx.addTerm(Term::Diffuse, diffuseSum);
  ctx.addTerm(Term::Specular, specularSum);
  ctx.addTerm(Term::Indirect, indirect);
  Color result = ambient + diffuseSum + specularSum + indirect;
  result.a = 1.f;
  return result;
}

Vec3 tangentFrameU(const Vec3& N, const Vec3& preferred, const Vec3& dPdu) {
  Vec3 u = tangentPart(N, preferred);
  if (u != Vec3(0.f)) return u;
  u = tangentPart(N, dPdu);
  if (u != Vec3(0.f)) return u;
  Vec3 b;
  orthonormalBasis(N, u, b);
  return u;
}

float microfacetTerm(const LobeGeometry& g, float roughness, float& dotVH) {
  dotVH = 0.f;
  if (roughness <= 0.f || g.dotNV <= 0.f || g.dotNL <= 0.f) return 0.f;
  const Vec3 H = normalize(g.V + g.L);
  const float dotNH = dot(g.N, H);
  dotVH = dot(g.V, H);
  if (dotNH <= 0.f || dotVH <= 0.f) return 0.f;
  const float m2 = roughness * roughness;
  const float cos2 = dotNH * dotNH;
  const float tan2 = (1.f - cos2) / cos2;
  const float D = std::exp(-tan2 / m2) / (m2 * cos2 * cos2);
  const float G = std::min({1.f, 2.f * dotNH * g.dotNV / dotVH, 2.f * dotNH * g.dotNL / dotVH});
  return D * G / (kPi * g.dotNV * g.dotNL);
}

float dielectricFresnel(float c, float ior) {
  if (ior <= 1.f) return 0.f;  // no interface, nothing reflected
  if (c <= 0.f) return 1.f;
  const float g = std::sqrt(ior * ior + c * c - 1.f);
  const float a = (g - c) / (g + c);
  const float b = (c * (g + c) - 1.f) / (c * (g - c) + 1.f);
  return 0.5f * a * a * (1.f + b * b);
}

}  // namespace pf
