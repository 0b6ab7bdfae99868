// What mib_glossy_reflection and mib_glossy_refraction share: the sample
// count rule, the anisotropy frame, normal perturbation, the edge ("Fresnel")
// weight, the distance fade, the dispersion tint and the material layers.
#pragma once

#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

#include "core/color.h"
#include "core/math.h"
#include "shading/shader.h"
#include "shading/shading_context.h"

namespace pf {

// Where glossy sample points come from. The shaders use Qmc; Independent
// (one hashed random point per sample) exists so tests can measure what the
// deterministic pattern buys.
enum class GlossyPattern { Qmc, Independent };

// Point i of n of a glossy shader's 2D pattern at this context.
Vec2 glossySample(const ShadingContext& ctx, uint64_t nodeId, GlossyPattern pattern, uint32_t i,
                  uint32_t n);

// The sampling a glossy shader does at one point.
struct GlossySampling {
  int count = 1;        // rays to trace
  bool mirror = false;  // samples <= 0: one unperturbed ray
  float uSpread = 0.f, vSpread = 0.f;
};
// samples <= 0 -> one mirror ray (no spread); nested inside another glossy
// shader's samples -> one sample.
GlossySampling glossySampling(const ShadingContext& ctx, int samples, float uSpread, float vSpread);

struct TangentFrame {
  Vec3 u, v;
};
// Isotropic: any orthonormal tangents of N. Anisotropic: u = `uAxis` (world),
// else dP/du, else the object's Z axis (Y when Z is along N), made
// perpendicular to N; v = `vAxis` made perpendicular to N, else cross(N, u).
TangentFrame glossyFrame(const SurfacePoint& hit, bool anisotropic, const Vec3& uAxis,
                         const Vec3& vAxis);

// (du, dv) for a 2D sample (a, r): angle 2 pi a, radius sqrt(r) (uniform on the disc); the
// sine and cosine within a few ulps of libm's (core/polynomial_trig.h), inline.
Vec2 glossyDiscOffset(Vec2 sample);

// glossyDiscOffset(glossySample(ctx, nodeId, pattern, first + k, n)) for k < count, the
// pattern's points drawn in one call.
void glossyDiscOffsets(const ShadingContext& ctx, uint64_t nodeId, GlossyPattern pattern,
                       uint32_t first, int count, uint32_t n, Vec2* out);

// normalize(N + du * uSpread * u + dv * vSpread * v).
Vec3 perturbNormal(const Vec3& N, const TangentFrame& frame, Vec2 offset, float uSpread,
                   float vSpread);

// edge = (1 + min(cosIn, 0))^edgeFactor; weight = edgeWeight * edge + baseWeight * (1 - edge),
// with cosIn = dot(I, n) of the (perturbed) normal: baseWeight facing, edgeWeight grazing.
float glossyEdgeWeight(float cosIn, float edgeFactor, float baseWeight, float edgeWeight);

// (1 - t / maxDistance)^falloff for a hit at t within maxDistance (> 0); falloff <= 0 means 2.
float glossyDistanceFade(float t, float maxDistance, float falloff);

// Refraction of unit `I` through the unit normal `n` (facing against I) with
// eta = n_from / n_to. Returns false on total internal reflection.
bool refractDirection(const Vec3& I, const Vec3& n, float eta, Vec3& out);

// The default "rainbow": red, yellow, white, (0.5, 1, 1), blue, magenta.
std::vector<Color> defaultGlossySpectrum();
// The spectrum at t in [0, 1], linearly interpolated (empty: white).
Color spectrumColor(const std::vector<Color>& spectrum, float t);
// A sample's color multiplier: spectrum(t) * dispersion + (1 - dispersion),
// t = du * dv + 0.5 clamped to [0, 1]. Alpha 1.
Color dispersionTint(const std::vector<Color>& spectrum, float dispersion, Vec2 offset);

// The RGB product of two colors, alpha 0 (terms carry no alpha).
inline Color rgbProduct(const Color& a, const Color& b) {
  return Color(a.r * b.r, a.g * b.g, a.b * b.b, 0.f);
}

// Evaluates a base/top/back material with `ctx`: an illumination shader writes
// its own terms at camera hits; any other shader's result goes to emission
// there, so beauty stays the sum of the passes. Null: black.
Color evalMaterialLayer(const Shader* shader, ShadingContext& ctx);
// Evaluates a shader whose result the caller accounts for (no terms written).
Color evalWithoutTerms(const Shader* shader, const ShadingContext& ctx);

// How a glossy shader's rays leave its point: their hits write no terms (the shader adds
// what they bring to its own pass), glossy shaders they meet take one sample when
// `nestedTakeOne`, and their misses see `missEnvironment` when set (else the material's).
struct GlossyRays {
  RayKind kind;
  float maxDistance;  // <= 0: unbounded
  bool nestedTakeOne;
  const Shader* missEnvironment;
};
// Room for a batch's trace results, not cleared first: traceBatch() writes each result
// before it is read, and the one-sample glossy shaders met at secondary hits would otherwise
// clear 16 results (384 bytes) per hit. TraceResult is trivially copyable and destructible.
class TraceResultSlots {
 public:
  TraceResult* data() { return reinterpret_cast<TraceResult*>(bytes_); }

 private:
  alignas(TraceResult) unsigned char bytes_[sizeof(TraceResult) * SceneServices::kTraceBatch];
};
static_assert(std::is_trivially_copyable_v<TraceResult> &&
              std::is_trivially_destructible_v<TraceResult>);

// SceneServices::traceBatch from `ctx` set up as `rays` says, restored afterwards: the
// same as tracing from a modified copy, without copying the context per shading point.
void traceGlossyRays(ShadingContext& ctx, const GlossyRays& rays, const Vec3* dirs, int n,
                     const uint64_t* sampleIds, TraceResult* out);

// Up to kSize of a glossy shader's samples at a time: their disc offsets, then the rays
// the shader keeps (each with its trace key, weight and offset), traced as one batch, then
// their results in sample order. Nothing is cleared between batches: begin() and addRay()
// write what trace() and the shader read.
struct GlossyBatch {
  static constexpr int kSize = SceneServices::kTraceBatch;

  // Samples [first, first + count) of n: their offsets (zero for a mirror), no rays yet.
  void begin(const ShadingContext& ctx, uint64_t nodeId, GlossyPattern pattern,
             const GlossySampling& sampling, uint32_t first, uint32_t n);
  void addRay(const Vec3& dir, uint64_t sampleId, float weight, Vec2 offset) {
    dirs[rayCount] = dir;
    ids[rayCount] = sampleId;
    weights[rayCount] = weight;
    rayOffsets[rayCount] = offset;
    ++rayCount;
  }
  void trace(ShadingContext& ctx, const GlossyRays& how) {
    traceGlossyRays(ctx, how, dirs, rayCount, ids, slots.data());
  }
  const TraceResult& result(int r) { return slots.data()[r]; }

  uint32_t first;
  int count;
  Vec2 offsets[kSize];  // of the batch's samples
  int rayCount;
  Vec3 dirs[kSize];
  uint64_t ids[kSize];
  float weights[kSize];
  Vec2 rayOffsets[kSize];  // the offset each ray's sample drew
  TraceResultSlots slots;
};

// A trace key for sample i of a node (decorrelates the child hits' patterns).
uint64_t glossyTraceId(uint64_t nodeId, uint32_t i);

// Factories with an explicit sample pattern (the registered types use Qmc);
// defined with each shader.
std::unique_ptr<Shader> createGlossyReflection(const ShaderInputs& inputs, GlossyPattern pattern);
std::unique_ptr<Shader> createGlossyRefraction(const ShaderInputs& inputs, GlossyPattern pattern);

}  // namespace pf
