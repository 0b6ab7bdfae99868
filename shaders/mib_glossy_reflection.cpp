// mib_glossy_reflection: multi-sampled glossy reflection (perturbed normals,
// optional anisotropy) added on top of a base material, with a distance limit
// that fades to the environment, per-sample edge weighting and dispersion.
#include <algorithm>

#include "shaders/glossy_inputs.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

// Stands in for the environment on misses when it is looked up once instead.
class NoEnvironment final : public Shader {
 public:
  Color eval(ShadingContext&) const override { return Color(0.f, 0.f, 0.f, 0.f); }
};

class MibGlossyReflection final : public Shader {
 public:
  MibGlossyReflection(const ShaderInputs& in, GlossyPattern pattern)
      : glossy_(in),
        base_(in.get("base_material")),
        reflectionColor_(in.get("reflection_color")),
        environmentColor_(in.get("environment_color")),
        baseWeight_(in.get("reflection_base_weight")),
        edgeWeight_(in.get("reflection_edge_weight")),
        environment_(in.get("environment")),
        singleEnvSample_(in.get("single_env_sample").boolean()),
        pattern_(pattern) {}

  bool writesLightingTerms() const override { return true; }

  Color eval(ShadingContext& ctx) const override {
    Color base = evalMaterialLayer(base_.link, ctx);
    Color added = reflection(ctx);
    ctx.addTerm(Term::GlossyReflection, added);
    Color result = base + added;
    result.a = 1.f;
    return result;
  }

 private:
  // What the shader adds to its base material (alpha 0).
  Color reflection(ShadingContext& ctx) const {
    const float baseWeight = baseWeight_.scalar(ctx), edgeWeight = edgeWeight_.scalar(ctx);
    if (baseWeight <= 0.f && edgeWeight <= 0.f) return Color(0.f, 0.f, 0.f, 0.f);
    const GlossySetup setup = glossy_.setup(ctx);
    const GlossySampling& s = setup.sampling;
    const SurfacePoint& hit = ctx.hit;
    const TangentFrame& frame = setup.frame;
    const float maxDistance = setup.maxDistance;
    const float falloff = setup.falloff;
    const float edgeFactor = setup.edgeFactor;
    const float dispersion = setup.dispersion;
    const Shader* environment = environment_.link;  // else the material's, else the camera's

    // The rays' misses see this shader's environment (or nothing, when it is looked up
    // once afterwards); glossy shaders they hit take one sample.
    const GlossyRays rays{RayKind::Reflection, maxDistance, s.count > 1,
                          singleEnvSample_ ? &noEnvironment_ : environment};

    const Vec3 mirror = reflect(hit.I, hit.N);
    const uint32_t n = static_cast<uint32_t>(s.count);
    Color work, envSum, envWeight;
    int counted = 0;
    bool mirrorUsed = false;
    // The samples in batches: their rays first, traced together, then their results added
    // in sample order.
    GlossyBatch batch;
    for (uint32_t first = 0; first < n; first += GlossyBatch::kSize) {
      batch.begin(ctx, nodeId(), pattern_, s, first, n);
      for (int k = 0; k < batch.count; ++k) {
        const Vec2 offset = batch.offsets[k];
        const Vec3 normal =
            s.mirror ? hit.N : perturbNormal(hit.N, frame, offset, s.uSpread, s.vSpread);
        Vec3 d = reflect(hit.I, normal);
        float cosIn = dot(hit.I, normal);
        if (dot(d, hit.Ng) < 0.f) {  // below the surface: once the mirror ray, then skipped
          if (mirrorUsed) continue;
          mirrorUsed = true;
          d = mirror;
          cosIn = hit.dotNd;
        }
        batch.addRay(d, glossyTraceId(nodeId(), first + static_cast<uint32_t>(k)),
                     glossyEdgeWeight(cosIn, edgeFactor, baseWeight, edgeWeight), offset);
      }
      batch.trace(ctx, rays);
      counted += batch.rayCount;
      for (int r = 0; r < batch.rayCount; ++r) {
        const TraceResult& tr = batch.result(r);
        const float w = batch.weights[r];
        const Color tint = glossy_.tint(dispersion, batch.rayOffsets[r]);
        float envShare = w;
        if (tr.hit) {
          const float f =
              maxDistance > 0.f ? glossyDistanceFade(tr.distance, maxDistance, falloff) : 1.f;
          work += rgbProduct(tint, tr.color) * (f * w);
          envShare = (1.f - f) * w;
          if (envShare > 0.f && !singleEnvSample_)
            envSum += rgbProduct(tint, ctx.scene().environment(ctx, batch.dirs[r], environment)) *
                      envShare;
        } else if (!singleEnvSample_) {
          envSum += rgbProduct(tint, tr.color) * w;  // the environment along d
        }
        if (singleEnvSample_) envWeight += tint * envShare;
      }
    }
    if (counted == 0) return Color(0.f, 0.f, 0.f, 0.f);
    const float inv = 1.f / static_cast<float>(counted);
    Color envPart = envSum * inv;
    if (singleEnvSample_ && !envWeight.isBlack())
      envPart = rgbProduct(envWeight * inv, ctx.scene().environment(ctx, mirror, environment));
    return rgbProduct(work * inv, reflectionColor_.color(ctx)) +
           rgbProduct(envPart, environmentColor_.color(ctx));
  }

  GlossyInputs glossy_;
  Input base_, reflectionColor_, environmentColor_, baseWeight_, edgeWeight_, environment_;
  bool singleEnvSample_;
  GlossyPattern pattern_;
  NoEnvironment noEnvironment_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext&) {
  return createGlossyReflection(inputs, GlossyPattern::Qmc);
}

}  // namespace

std::unique_ptr<Shader> createGlossyReflection(const ShaderInputs& inputs, GlossyPattern pattern) {
  return std::make_unique<MibGlossyReflection>(inputs, pattern);
}

const ShaderType& mibGlossyReflectionType() {
  static const ShaderType type{
      "mib_glossy_reflection",
      "Multi-sampled glossy reflection added on top of a base material.",
      glossyParams({
          shaderParam("base_material", "Surface the reflections are added to (its own passes)."),
          colorParam("reflection_color", Color(0.f, 0.f, 0.f, 0.f),
                     "Multiplier of reflected objects."),
          scalarParam("max_distance", 0.f,
                      "Reach of reflection rays; 0 = unlimited. Hits fade to the environment "
                      "as their distance approaches it."),
          glossyFalloffParam(),
          colorParam("environment_color", Color(0.f, 0.f, 0.f, 0.f),
                     "Multiplier of the environment seen by missing or faded rays."),
          scalarParam("reflection_base_weight", 0.2f, "Weight where the surface faces the ray."),
          scalarParam("reflection_edge_weight", 1.f, "Weight at grazing angles (edges)."),
          glossyEdgeFactorParam(),
          shaderParam("environment",
                      "Environment for this shader; else the material's, else the scene's."),
          booleanParam("single_env_sample", true,
                       "Look the environment up once along the mirror direction, weighted by "
                       "the samples that needed it, instead of once per sample."),
          integerParam("samples", 16, "Glossy rays per shading point; 0 = one mirror ray."),
          scalarParam("u_spread", 0.5f, "Normal perturbation along u."),
          scalarParam("v_spread", 0.5f,
                      "Normal perturbation along v; differing spreads are anisotropic."),
      }),
      create,
  };
  return type;
}

}  // namespace pf
