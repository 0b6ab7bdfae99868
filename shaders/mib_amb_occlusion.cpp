// mib_amb_occlusion (version 2): ambient / reflection occlusion by probe rays,
// with environment sampling and bent normals. At camera hits it also writes
// the utility passes, however it is wired in (texture, material, light).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/sampling.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {
namespace {

// A probe restarts just beyond each hit the label rules reject; after this
// many it counts as open (a guard against pathological stacks of stand-ins).
constexpr int kMaxRejectedHits = 64;

enum class OutputMode : int {
  Standard = 0,
  Environment = 1,
  BentWorld = 2,
  BentCamera = 3,
  BentObject = 4
};

struct LabelRules {
  int inclExcl = 0;  // > 0: only this label occludes; < 0: this label does not occlude
  int nonSelf = 0;   // > 0: this label does not occlude points of the same label
  bool any() const { return inclExcl != 0 || nonSelf != 0; }
  bool occludes(int hitLabel, int ownLabel) const {
    if (nonSelf > 0 && hitLabel == nonSelf && ownLabel == nonSelf) return false;
    if (inclExcl > 0) return hitLabel == inclExcl;
    if (inclExcl < 0) return hitLabel != -inclExcl;
    return true;
  }
};

// What the probes found, before it is turned into a color.
struct Probes {
  int counted = 0;
  float visible = 0.f;  // unoccluded share, summed over counted samples
  Vec3 bent{0.f};       // unoccluded directions, weighted like `visible`
  Color env{0.f, 0.f, 0.f, 0.f};
  float occlusion() const { return visible / static_cast<float>(std::max(counted, 1)); }
};

Color encodeDirection(const Vec3& b, float alpha) {
  return Color(0.5f * (b.x + 1.f), 0.5f * (b.y + 1.f), 0.5f * (b.z + 1.f), alpha);
}

class MibAmbOcclusion final : public Shader {
 public:
  explicit MibAmbOcclusion(const ShaderInputs& in)
      : samples_(in.get("samples").integer()),
        bright_(in.get("bright")),
        dark_(in.get("dark")),
        spread_(in.get("spread")),
        maxDistance_(in.get("max_distance")),
        reflective_(in.get("reflective").boolean()),
        mode_(static_cast<OutputMode>(in.get("output_mode").integer())),
        occlusionInAlpha_(in.get("occlusion_in_alpha").boolean()),
        falloff_(in.get("falloff")),
        labels_{in.get("id_inclexcl").integer(), in.get("id_nonself").integer()} {}

  Color eval(ShadingContext& ctx) const override {
    const float maxDistance = std::max(0.f, maxDistance_.scalar(ctx));
    const Probes p = probe(ctx, std::clamp(spread_.scalar(ctx), 0.f, 1.f), maxDistance,
                           maxDistance > 0.f ? falloff(ctx) : 1.f);
    const float occ = p.occlusion();
    const SurfacePoint& hit = ctx.hit;
    const Vec3 bentWorld = normalize(hit.N + p.bent);

    Color result;
    Color bright, dark;
    const bool needMix =
        mode_ == OutputMode::Standard || mode_ == OutputMode::Environment || ctx.isPrimary();
    if (needMix) {
      bright = bright_.color(ctx);
      dark = dark_.color(ctx);
    }
    const Color mix = bright * occ + dark * (1.f - occ);
    switch (mode_) {
      case OutputMode::Standard:
        result = Color(mix.r, mix.g, mix.b, occlusionInAlpha_ ? occ : mix.a);
        break;
      case OutputMode::Environment: {
        const Color env = p.env / static_cast<float>(std::max(p.counted, 1));
        result = Color(dark.r + bright.r * env.r, dark.g + bright.g * env.g,
                       dark.b + bright.b * env.b, occlusionInAlpha_ ? occ : 1.f);
        break;
      }
      case OutputMode::BentWorld:
      case OutputMode::BentCamera:
      case OutputMode::BentObject:
        result = encodeDirection(inOutputSpace(ctx, bentWorld), occlusionInAlpha_ ? occ : 1.f);
        break;
    }

    // The utility passes: the standard mix with the occlusion in alpha, and
    // (for ambient occlusion) the world-space bent normal, whatever the mode.
    if (reflective_) {
      ctx.setTerm(Term::ReflectionOcclusion, Color(mix.r, mix.g, mix.b, occ));
    } else {
      ctx.setTerm(Term::Occlusion, Color(mix.r, mix.g, mix.b, occ));
      ctx.setTerm(Term::BentNormal, encodeDirection(bentWorld, occ));
    }
    return result;
  }

 private:
  float falloff(ShadingContext& ctx) const {
    const float f = falloff_.scalar(ctx);
    return f > 0.f ? f : 1.f;
  }

  Probes probe(ShadingContext& ctx, float spread, float maxDistance, float falloff) const {
    const SurfacePoint& hit = ctx.hit;
    const bool wantEnv = mode_ == OutputMode::Environment;
    const uint32_t n = static_cast<uint32_t>(samples_);
    Vec3 t, b;
    orthonormalBasis(hit.N, t, b);
    Probes p;
    const ShaderPattern2D pattern = ctx.pattern2D(nodeId(), SamplePurpose::Occlusion, n);
    if (!labels_.any() && maxDistance <= 0.f) {
      probeInBatches(ctx, pattern, t, b, spread, p);
      return p;
    }
    for (uint32_t i = 0; i < n; ++i) {
      const Vec2 u = pattern.at(i);
      Vec3 d = toWorld(cosineHemisphere(u), t, b, hit.N);
      d = normalize(hit.N * (1.f - spread) + d * spread);
      if (reflective_) d = reflect(hit.I, d);
      if (dot(d, hit.Ng) < 0.f) continue;  // below the surface: not counted
      ++p.counted;
      float distance = 0.f;
      if (!occluderAlong(ctx, d, maxDistance, distance)) {
        p.visible += 1.f;
        p.bent += d;
        if (wantEnv) p.env += ctx.scene().environment(ctx, d);
      } else if (maxDistance > 0.f) {
        // Nearer occluders occlude more: f runs from 0 at the point to 1 at max_distance.
        const float f = std::pow(std::min(distance / maxDistance, 1.f), falloff);
        p.visible += f;
        p.bent += d * f;
        if (wantEnv) p.env += ctx.scene().environment(ctx, d) * f;
      }
    }
    return p;
  }

  // The common case, any hit occluding fully: the probes of the point go to the scene in
  // batches (traced as packets). Sums are taken in the same order as probe()'s loop.
  void probeInBatches(ShadingContext& ctx, const ShaderPattern2D& pattern, const Vec3& t,
                      const Vec3& b, float spread, Probes& p) const {
    const SurfacePoint& hit = ctx.hit;
    const bool wantEnv = mode_ == OutputMode::Environment;
    const uint32_t n = static_cast<uint32_t>(samples_);
    constexpr int kBatch = SceneServices::kAnyHitBatch;
    Vec3 origins[kBatch], dirs[kBatch];
    bool occluded[kBatch];
    // Every probe traced leaves on the side Ng points to (the others are not counted), so
    // they share spawnOrigin's answer for that side.
    const Vec3 above = ctx.spawnOrigin(hit.Ng);
    Vec2 u[kBatch];
    Vec3 local[kBatch];
    for (uint32_t first = 0; first < n; first += kBatch) {
      const int count = static_cast<int>(std::min(n, first + kBatch) - first);
      pattern.at(first, count, u);
      cosineHemisphereBatch(u, count, local);
      // In a loop of its own, which the compiler vectorizes (see passes/CMakeLists.txt).
      for (int k = 0; k < count; ++k)
        local[k] = normalize(hit.N * (1.f - spread) + toWorld(local[k], t, b, hit.N) * spread);
      int m = 0;
      for (int k = 0; k < count; ++k) {
        Vec3 d = local[k];
        if (reflective_) d = reflect(hit.I, d);
        if (dot(d, hit.Ng) < 0.f) continue;  // below the surface: not counted
        dirs[m] = d;
        origins[m] = above;
        ++m;
      }
      ctx.scene().anyHits(origins, dirs, m, 0.f, 0.f, hit.time, RayKind::Occlusion, occluded);
      p.counted += m;
      for (int k = 0; k < m; ++k) {
        if (occluded[k]) continue;
        p.visible += 1.f;
        p.bent += dirs[k];
        if (wantEnv) p.env += ctx.scene().environment(ctx, dirs[k]);
      }
    }
  }

  // Whether an occluding hit lies along d within maxDistance (<= 0: any
  // distance); its distance when maxDistance > 0. Hits the label rules reject
  // let the probe continue past them.
  bool occluderAlong(const ShadingContext& ctx, const Vec3& d, float maxDistance,
                     float& distance) const {
    const SceneServices& scene = ctx.scene();
    const Vec3 origin = ctx.spawnOrigin(d);
    if (!labels_.any() && maxDistance <= 0.f)
      return scene.anyHit(origin, d, 0.f, 0.f, ctx.hit.time, RayKind::Occlusion);
    float tnear = 0.f;
    for (int k = 0; k < kMaxRejectedHits; ++k) {
      ProbeHit h;
      if (!scene.probe(origin, d, tnear, maxDistance, ctx.hit.time, RayKind::Occlusion, h))
        return false;
      if (labels_.occludes(h.label, ctx.hit.label)) {
        distance = h.distance;
        return true;
      }
      tnear = h.distance + std::max(h.distance * 1e-5f, 1e-6f);
      if (maxDistance > 0.f && tnear >= maxDistance) return false;
    }
    return false;
  }

  Vec3 inOutputSpace(const ShadingContext& ctx, const Vec3& world) const {
    if (mode_ == OutputMode::BentCamera)
      return normalize(transformDir(ctx.scene().worldToCamera(), world));
    // Normals go to object space by the inverse transpose of worldToObject.
    if (mode_ == OutputMode::BentObject)
      return normalize(transformNormal(ctx.hit.objectToWorld, world));
    return world;
  }

  int samples_;
  Input bright_, dark_, spread_, maxDistance_;
  bool reflective_;
  OutputMode mode_;
  bool occlusionInAlpha_;
  Input falloff_;
  LabelRules labels_;
};

std::unique_ptr<Shader> create(const ShaderInputs& inputs, const ShaderBuildContext&) {
  // samples and output_mode are in their table ranges (ShaderInputs checks them).
  return std::make_unique<MibAmbOcclusion>(inputs);
}

}  // namespace

const ShaderType& mibAmbOcclusionType() {
  static const ShaderType type{
      "mib_amb_occlusion",
      "Ambient / reflection occlusion by probe rays (version 2): occlusion mix, environment "
      "sampling or bent normals; also usable as a texture, material or user-light shader.",
      {
          integerParam("samples", 16, {1, 65536}, "Number of probe rays (1-65536)."),
          colorParam("bright", Color(1.f, 1.f, 1.f, 1.f), "Color where nothing occludes."),
          colorParam("dark", Color(0.f, 0.f, 0.f, 0.f), "Color where everything occludes."),
          scalarParam("spread", 0.8f,
                      "Cone of the probes: 0 = the single direction N (or the mirror direction), "
                      "1 = the whole hemisphere."),
          scalarParam("max_distance", 0.f,
                      "Probe reach; 0 = unbounded (any hit occludes fully). Otherwise hits "
                      "occlude more the nearer they are and nothing beyond it occludes."),
          booleanParam("reflective", false,
                       "Probe around the mirror direction instead of N (reflection occlusion)."),
          integerParam("output_mode", 0, {0, 4},
                       "0 occlusion (bright/dark mix), 1 environment sampling (dark + bright x "
                       "the unoccluded environment), 2/3/4 bent normal encoded (b + 1) / 2 in "
                       "world / camera / object space."),
          booleanParam("occlusion_in_alpha", false,
                       "Put the scalar occlusion (1 = open) in alpha, in any output mode."),
          scalarParam("falloff", 1.f,
                      "With max_distance: occlusion of a hit at distance t is 1 - (t / "
                      "max_distance)^falloff; 1 linear, below 1 faster; <= 0 means 1."),
          integerParam("id_inclexcl", 0,
                       "Instance label: > 0 only instances with this label occlude, < 0 "
                       "instances with label -id_inclexcl do not; 0 off."),
          integerParam("id_nonself", 0,
                       "Instance label that does not occlude points of instances with the same "
                       "label (stand-in geometry); 0 off."),
      },
      create,
  };
  return type;
}

}  // namespace pf
