// mib_glossy_refraction: multi-sampled glossy refraction (perturbed normals or
// directions) added on top of a top material, fading into a deep material
// with distance; a separate back material for rays that hit the back face.
#include <algorithm>

#include "shaders/glossy_inputs.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

class MibGlossyRefraction final : public Shader {
 public:
  MibGlossyRefraction(const ShaderInputs& in, GlossyPattern pattern)
      : glossy_(in),
        top_(in.get("top_material")),
        deep_(in.get("deep_material")),
        back_(in.get("back_material")),
        refractionColor_(in.get("refraction_color")),
        baseWeight_(in.get("refraction_base_weight")),
        edgeWeight_(in.get("refraction_edge_weight")),
        ior_(in.get("ior")),
        reverseBack_(in.get("render_reverse_of_back_material").boolean()),
        pattern_(pattern) {}

  bool writesLightingTerms() const override { return true; }

  Color eval(ShadingContext& ctx) const override {
    if (ctx.hit.backside && back_.link) {
      if (!reverseBack_) return evalMaterialLayer(back_.link, ctx);
      // The normal of the outside: lights outside the object shade its inside.
      ShadingContext flipped = ctx;
      flipped.hit.N = -ctx.hit.N;
      flipped.hit.Ng = -ctx.hit.Ng;
      flipped.hit.dotNd = -ctx.hit.dotNd;
      return evalMaterialLayer(back_.link, flipped);
    }
    Color top = evalMaterialLayer(top_.link, ctx);
    Color added = refraction(ctx);
    ctx.addTerm(Term::GlossyRefraction, added);
    Color result = top + added;
    result.a = 1.f;
    return result;
  }

 private:
  // What the shader adds to its top material, deep material included (alpha 0).
  Color refraction(ShadingContext& ctx) const {
    const float baseWeight = baseWeight_.scalar(ctx), edgeWeight = edgeWeight_.scalar(ctx);
    if (baseWeight <= 0.f && edgeWeight <= 0.f) return Color(0.f, 0.f, 0.f, 0.f);
    const SurfacePoint& hit = ctx.hit;
    float ior = ior_.scalar(ctx);
    const bool perturbDirection = ior <= 0.f;  // ior 0: "direction perturbing mode"
    if (!perturbDirection && hit.backside) ior = 1.f / ior;
    const float eta = perturbDirection ? 1.f : 1.f / ior;

    const GlossySetup setup = glossy_.setup(ctx);
    const GlossySampling& s = setup.sampling;
    const TangentFrame& frame = setup.frame;
    const float maxDistance = setup.maxDistance;
    const float falloff = setup.falloff;
    const float edgeFactor = setup.edgeFactor;
    const float dispersion = setup.dispersion;

    const GlossyRays rays{RayKind::Refraction, maxDistance, s.count > 1, nullptr};

    const uint32_t n = static_cast<uint32_t>(s.count);
    Color work;
    float deep = 0.f;
    int counted = 0;
    bool straightUsed = false;
    // The samples in batches: their rays first, traced together, then their results added
    // in sample order.
    GlossyBatch batch;
    for (uint32_t first = 0; first < n; first += GlossyBatch::kSize) {
      batch.begin(ctx, nodeId(), pattern_, s, first, n);
      for (int k = 0; k < batch.count; ++k) {
        const Vec2 offset = batch.offsets[k];
        Vec3 d;
        float cosIn = hit.dotNd;
        if (perturbDirection) {
          d = normalize(hit.I + offset.x * s.uSpread * frame.u + offset.y * s.vSpread * frame.v);
        } else {
          Vec3 normal = perturbNormal(hit.N, frame, offset, s.uSpread, s.vSpread);
          cosIn = dot(hit.I, normal);
          if (!refractDirection(hit.I, normal, eta, d)) continue;  // total internal reflection
        }
        if (dot(d, hit.Ng) >= 0.f) {  // not through the surface: once the unperturbed ray
          if (straightUsed) continue;
          straightUsed = true;
          cosIn = hit.dotNd;
          if (perturbDirection)
            d = hit.I;
          else if (!refractDirection(hit.I, hit.N, eta, d))
            continue;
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
        if (tr.hit) {
          const float f =
              maxDistance > 0.f ? glossyDistanceFade(tr.distance, maxDistance, falloff) : 1.f;
          work += rgbProduct(tint, tr.color) * (f * w);
          deep += 1.f - f;
        } else if (maxDistance > 0.f) {
          deep += 1.f;  // nothing within reach: the deep material
        } else {
          work += rgbProduct(tint, tr.color) * w;  // the environment
        }
      }
    }
    if (counted == 0) return Color(0.f, 0.f, 0.f, 0.f);
    const float inv = 1.f / static_cast<float>(counted);
    work *= inv;
    deep *= inv;
    if (deep > 0.f && deep_.link) {
      Color d = evalWithoutTerms(deep_.link, ctx);
      work += Color(d.r, d.g, d.b, 0.f) * deep;
    }
    return rgbProduct(work, refractionColor_.color(ctx));
  }

  GlossyInputs glossy_;
  Input top_, deep_, back_, refractionColor_, baseWeight_, edgeWeight_, ior_;
  bool reverseBack_;
  GlossyPattern pattern_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext&) {
  return createGlossyRefraction(inputs, GlossyPattern::Qmc);
}

}  // namespace

std::unique_ptr<Shader> createGlossyRefraction(const ShaderInputs& inputs, GlossyPattern pattern) {
  return std::make_unique<MibGlossyRefraction>(inputs, pattern);
}

const ShaderType& mibGlossyRefractionType() {
  static const ShaderType type{
      "mib_glossy_refraction",
      "Multi-sampled glossy refraction added on top of a top material, fading to a deep material.",
      glossyParams({
          shaderParam("top_material", "Surface of the top layer, added as it is (its own passes)."),
          shaderParam("deep_material",
                      "Interior seen where refraction rays reach max_distance (max_distance > 0)."),
          shaderParam("back_material",
                      "Material for hits on the back face (by the geometric normal), used "
                      "instead of the refraction."),
          booleanParam("render_reverse_of_back_material", false,
                       "Shade back_material with the normal of the outside (translucency)."),
          colorParam("refraction_color", Color(0.f, 0.f, 0.f, 0.f),
                     "Multiplier of the refraction (deep material included)."),
          scalarParam("max_distance", 0.f,
                      "Reach of refraction rays; 0 = unlimited. Hits fade to deep_material as "
                      "their distance approaches it; misses are deep_material."),
          glossyFalloffParam(),
          scalarParam("refraction_base_weight", 1.f, "Weight where the surface faces the ray."),
          scalarParam("refraction_edge_weight", 0.2f, "Weight at grazing angles (edges)."),
          glossyEdgeFactorParam(),
          scalarParam("ior", 1.f,
                      "Index of refraction (inverted on the back side); 0 = perturb the ray "
                      "direction instead of the normal."),
          integerParam("samples", 16, "Glossy rays per shading point; 0 = one unperturbed ray."),
          scalarParam("u_spread", 0.5f, "Perturbation along u."),
          scalarParam("v_spread", 0.5f, "Perturbation along v; differing spreads are anisotropic."),
      }),
      create,
  };
  return type;
}

}  // namespace pf
