// Sample generation and lobe evaluation shared by the two glossy shaders.
#include "shaders/glossy_sampling.h"

#include <algorithm>
#include <cmath>

#include "core/hash.h"
#include "core/polynomial_trig.h"
#include "core/sampler.h"

namespace pf {
namespace {

// v made perpendicular to n and normalized; zero when v is zero or along n.
Vec3 tangentPart(const Vec3& n, const Vec3& v) {
  float len = length(v);
  if (len <= 0.f) return Vec3(0.f);
  Vec3 t = v - n * dot(n, v);
  return length(t) > 1e-4f * len ? normalize(t) : Vec3(0.f);
}

// glossyDiscOffset, inline so that a batch's loop vectorizes.
inline Vec2 discOffset(Vec2 sample) {
  float s, c;
  sinCosOfTurns(sample.x, s, c);  // of the angle 2 pi a
  const float radius = std::sqrt(sample.y);
  return Vec2(s * radius, c * radius);
}

Color rgbOnly(const Color& c) {
  return Color(c.r, c.g, c.b, 0.f);
}

}  // namespace

Vec2 glossySample(const ShadingContext& ctx, uint64_t nodeId, GlossyPattern pattern, uint32_t i,
                  uint32_t n) {
  if (pattern == GlossyPattern::Qmc) return ctx.sample2D(nodeId, SamplePurpose::Glossy, i, n);
  // The first point of a pattern of its own: a hashed, independent random point.
  uint64_t index = static_cast<uint64_t>(ctx.pixelSample()) * n + i;
  return sample2D(ctx.pathKey().with(nodeId).with(SamplePurpose::Glossy).with(index + 1), 0);
}

GlossySampling glossySampling(const ShadingContext& ctx, int samples, float uSpread,
                              float vSpread) {
  GlossySampling s;
  if (samples <= 0) {
    s.mirror = true;
    return s;
  }
  s.count = ctx.insideGlossySamples ? 1 : samples;
  s.uSpread = uSpread;
  s.vSpread = vSpread;
  return s;
}

TangentFrame glossyFrame(const SurfacePoint& hit, bool anisotropic, const Vec3& uAxis,
                         const Vec3& vAxis) {
  const Vec3& N = hit.N;
  TangentFrame f;
  if (!anisotropic) {
    orthonormalBasis(N, f.u, f.v);
    return f;
  }
  f.u = tangentPart(N, uAxis);
  if (f.u == Vec3(0.f)) f.u = tangentPart(N, hit.dPdu);
  if (f.u == Vec3(0.f) && hit.instance >= 0) {
    f.u = tangentPart(N, transformDir(hit.objectToWorld, Vec3(0.f, 0.f, 1.f)));
    if (f.u == Vec3(0.f))
      f.u = tangentPart(N, transformDir(hit.objectToWorld, Vec3(0.f, 1.f, 0.f)));
  }
  if (f.u == Vec3(0.f)) {
    orthonormalBasis(N, f.u, f.v);
    return f;
  }
  f.v = tangentPart(N, vAxis);
  if (f.v == Vec3(0.f)) f.v = cross(N, f.u);
  return f;
}

Vec2 glossyDiscOffset(Vec2 sample) {
  return discOffset(sample);
}

void glossyDiscOffsets(const ShadingContext& ctx, uint64_t nodeId, GlossyPattern pattern,
                       uint32_t first, int count, uint32_t n, Vec2* out) {
  if (pattern == GlossyPattern::Qmc) {
    const ShaderPattern2D points = ctx.pattern2D(nodeId, SamplePurpose::Glossy, n);
    if (count == 1)
      out[0] = points.at(first);  // a nested shader's one sample: no vector loop
    else
      points.at(first, count, out);
  } else {
    for (int k = 0; k < count; ++k)
      out[k] = glossySample(ctx, nodeId, pattern, first + static_cast<uint32_t>(k), n);
  }
  for (int k = 0; k < count; ++k) out[k] = discOffset(out[k]);
}

Vec3 perturbNormal(const Vec3& N, const TangentFrame& frame, Vec2 offset, float uSpread,
                   float vSpread) {
  return normalize(N + offset.x * uSpread * frame.u + offset.y * vSpread * frame.v);
}

float glossyEdgeWeight(float cosIn, float edgeFactor, float baseWeight, float edgeWeight) {
  float edge = std::pow(std::max(1.f + std::min(cosIn, 0.f), 0.f), edgeFactor);
  return edgeWeight * edge + baseWeight * (1.f - edge);
}

float glossyDistanceFade(float t, float maxDistance, float falloff) {
  if (falloff <= 0.f) falloff = 2.f;
  float x = std::clamp(1.f - t / maxDistance, 0.f, 1.f);
  return std::pow(x, falloff);
}

bool refractDirection(const Vec3& I, const Vec3& n, float eta, Vec3& out) {
  float c1 = -dot(I, n);
  float k = 1.f - eta * eta * (1.f - c1 * c1);
  if (k < 0.f) return false;
  out = normalize(eta * I + (eta * c1 - std::sqrt(k)) * n);
  return true;
}

std::vector<Color> defaultGlossySpectrum() {
  return {Color(1.f, 0.f, 0.f),  Color(1.f, 1.f, 0.f), Color(1.f, 1.f, 1.f),
          Color(0.5f, 1.f, 1.f), Color(0.f, 0.f, 1.f), Color(1.f, 0.f, 1.f)};
}

Color spectrumColor(const std::vector<Color>& spectrum, float t) {
  if (spectrum.empty()) return Color(1.f, 1.f, 1.f);
  if (spectrum.size() == 1) return spectrum[0];
  float x = std::clamp(t, 0.f, 1.f) * static_cast<float>(spectrum.size() - 1);
  size_t i = std::min(static_cast<size_t>(x), spectrum.size() - 2);
  float f = x - static_cast<float>(i);
  return spectrum[i] * (1.f - f) + spectrum[i + 1] * f;
}

Color dispersionTint(const std::vector<Color>& spectrum, float dispersion, Vec2 offset) {
  Color s = spectrumColor(spectrum, std::clamp(offset.x * offset.y + 0.5f, 0.f, 1.f));
  Color tint = s * dispersion + Color::gray(1.f - dispersion);
  tint.a = 1.f;
  return tint;
}

Color evalMaterialLayer(const Shader* shader, ShadingContext& ctx) {
  if (!shader) return Color(0.f, 0.f, 0.f, 0.f);
  Color c = shader->eval(ctx);
  if (!shader->writesLightingTerms()) ctx.addTerm(Term::Emission, rgbOnly(c));
  return c;
}

Color evalWithoutTerms(const Shader* shader, const ShadingContext& ctx) {
  if (!shader) return Color(0.f, 0.f, 0.f, 0.f);
  ShadingContext quiet = ctx;
  quiet.setTermSink(nullptr);
  return shader->eval(quiet);
}

void GlossyBatch::begin(const ShadingContext& ctx, uint64_t nodeId, GlossyPattern pattern,
                        const GlossySampling& sampling, uint32_t firstSample, uint32_t n) {
  first = firstSample;
  count = static_cast<int>(std::min<uint32_t>(kSize, n - firstSample));
  rayCount = 0;
  if (sampling.mirror)
    std::fill_n(offsets, count, Vec2(0.f, 0.f));
  else
    glossyDiscOffsets(ctx, nodeId, pattern, first, count, n, offsets);
}

void traceGlossyRays(ShadingContext& ctx, const GlossyRays& rays, const Vec3* dirs, int n,
                     const uint64_t* sampleIds, TraceResult* out) {
  TermSink* const terms = ctx.termSink();
  const bool inside = ctx.insideGlossySamples;
  const Shader* const environment = ctx.materialEnvironment;
  ctx.setTermSink(nullptr);
  ctx.insideGlossySamples = inside || rays.nestedTakeOne;
  if (rays.missEnvironment) ctx.materialEnvironment = rays.missEnvironment;
  ctx.scene().traceBatch(ctx, dirs, n, rays.kind, rays.maxDistance, sampleIds, out);
  ctx.setTermSink(terms);
  ctx.insideGlossySamples = inside;
  ctx.materialEnvironment = environment;
}

uint64_t glossyTraceId(uint64_t nodeId, uint32_t i) {
  return hashCombine(nodeId, i + 1);
}

}  // namespace pf
