// Renders one pixel: camera samples through the shading network into terms.
#include "render/pixel_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "io/cryptomatte.h"

#include "render/motion_vectors.h"

namespace pf {
namespace {

// Replaces non-finite channels by 0 so no NaN/Inf reaches a pass; counts them.
uint64_t sanitize(Color& c) {
  uint64_t bad = 0;
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(c[i])) {
      c[i] = 0.f;
      ++bad;
    }
  return bad;
}

void accumulate(TermSink& into, TermSink& sample, PixelStats& stats) {
  for (int t = 0; t < kTermCount; ++t) {
    Color c = sample.get(static_cast<Term>(t));
    stats.nonFiniteSamples += sanitize(c);
    into.add(static_cast<Term>(t), c);
  }
  for (Term t : {Term::Diffuse, Term::Specular})
    for (int g = 0; g < sample.lightGroupCount(); ++g) {
      Color c = sample.groupTerms(t)[g];
      stats.nonFiniteSamples += sanitize(c);
      into.addGroup(t, g, c);
    }
}

}  // namespace

PixelRenderer::PixelRenderer(const RenderScene& scene, const PassLayout& layout, Film& film)
    : scene_(scene), layout_(layout), film_(film) {
  if (!layout.needsCrypto()) return;
  for (const RenderInstance& i : scene.instances()) {
    objectIds_.push_back(cryptomatteId(i.name));
    assetIds_.push_back(cryptomatteId(i.asset));
  }
  for (const RenderMaterial& m : scene.materials()) materialIds_.push_back(cryptomatteId(m.name));
}

SampleHit PixelRenderer::renderSample(int x, int y, uint32_t s, TermSink& sample,
                                      PixelStats& /*stats*/) const {
  SampleKey pixelKey = SampleKey::forPixel(x, y);
  Vec2 jitter = sample2D(pixelKey.with(SamplePurpose::PixelFilter), s);
  // Over the shutter, stratified across the pixel's samples like the jitter.
  const float time =
      scene_.motionBlurred() ? sample1D(pixelKey.with(SamplePurpose::ShutterTime), s) : 0.5f;
  CameraRay ray =
      scene_.cameraRay(static_cast<float>(x) + jitter.x, static_cast<float>(y) + jitter.y, time);
  ShadingContext ctx(scene_, pixelKey, s);
  ctx.setTermSink(&sample);
  ctx.hit.time = time;
  if (!scene_.intersect(ray.origin, ray.direction, 0.f, 0.f, time, RayKind::Camera, ctx.hit)) {
    ctx.hit.I = ray.direction;
    Color env = scene_.cameraEnvironment(ctx, ray.direction);
    sample.add(Term::Background, Color(env.r, env.g, env.b, 0.f));
    return SampleHit{};
  }
  const SampleHit hit{1.f, ctx.hit.instance, ctx.hit.material};
  // The pixel's footprint on the surface, stretched at grazing angles (the
  // geometric mean of the two axes of the projected pixel).
  ctx.hit.footprint =
      scene_.camera().pixelWidthAt(ctx.hit.t) / std::sqrt(std::max(std::abs(ctx.hit.dotNd), 0.05f));
  bool decomposed = false;
  Color result = scene_.shadeSurface(ctx, &decomposed);
  if (!decomposed) sample.add(Term::Emission, Color(result.r, result.g, result.b, 1.f));
  return hit;
}

DataSample PixelRenderer::dataSample(int x, int y) const {
  DataSample d;
  // The middle of the shutter, so ids, depth and positions are of one instant.
  CameraRay ray =
      scene_.cameraRay(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, 0.5f);
  SurfacePoint hit;
  if (!scene_.intersect(ray.origin, ray.direction, 0.f, 0.f, 0.5f, RayKind::Data, hit)) return d;
  d.hit = true;
  d.depth = -transformPoint(scene_.camera().worldToCamera(), hit.P).z;
  d.normal = hit.N;
  d.position = hit.P;
  d.uv = hit.uv;
  d.instanceId = hit.instance + 1;
  d.materialId = hit.material + 1;
  if (layout_.needsMotion()) {
    d.motion = screenMotion(scene_, hit, MotionDirection::Forward);
    d.motionBack = screenMotion(scene_, hit, MotionDirection::Backward);
  }
  return d;
}

CryptoPixel PixelRenderer::cryptoPixel(const std::vector<SampleHit>& hits, float weight) const {
  CryptoPixel pixel;
  const size_t depth = static_cast<size_t>(layout_.cryptoDepth());
  auto idOf = [&](CryptoKind kind, const SampleHit& h) {
    const std::vector<float>& ids = kind == CryptoKind::Object  ? objectIds_
                                    : kind == CryptoKind::Asset ? assetIds_
                                                                : materialIds_;
    const int index = kind == CryptoKind::Material ? h.material : h.instance;
    return index >= 0 && static_cast<size_t>(index) < ids.size() ? ids[static_cast<size_t>(index)]
                                                                 : 0.f;
  };
  for (CryptoKind kind : layout_.cryptoKinds()) {
    // Sample counts per id, then weights: integers add exactly, so the coverages are the
    // same for any sample order and sum to alpha (coverage * weight) within rounding.
    std::vector<std::pair<float, int>> counts;
    for (const SampleHit& h : hits) {
      if (h.coverage == 0.f) continue;
      const float id = idOf(kind, h);
      auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) {
        return std::memcmp(&c.first, &id, sizeof id) == 0;
      });
      if (it == counts.end())
        counts.emplace_back(id, 1);
      else
        ++it->second;
    }
    auto bits = [](float f) {
      uint32_t b;
      std::memcpy(&b, &f, sizeof b);
      return b;
    };
    std::sort(counts.begin(), counts.end(), [&](const auto& a, const auto& b) {
      return a.second != b.second ? a.second > b.second : bits(a.first) < bits(b.first);
    });
    std::vector<std::pair<float, float>>& ranked = pixel.ranked[static_cast<size_t>(kind)];
    for (size_t k = 0; k < counts.size() && k < depth; ++k)
      ranked.emplace_back(counts[k].first, static_cast<float>(counts[k].second) * weight);
  }
  return pixel;
}

void PixelRenderer::render(int x, int y, PixelStats& stats) const {
  const int groups = static_cast<int>(scene_.lightGroups().size());
  const uint32_t samples = static_cast<uint32_t>(scene_.options().samples);
  TermSink sum(groups), sample(groups);
  float coverage = 0.f;
  std::vector<SampleHit> hits;
  if (layout_.needsCrypto()) hits.reserve(samples);
  for (uint32_t s = 0; s < samples; ++s) {
    sample.clear();
    const SampleHit hit = renderSample(x, y, s, sample, stats);
    coverage += hit.coverage;
    if (layout_.needsCrypto()) hits.push_back(hit);
    accumulate(sum, sample, stats);
  }
  // Average: scale every term (and group term) by 1/samples.
  TermSink mean(groups);
  float inv = 1.f / static_cast<float>(samples);
  for (int t = 0; t < kTermCount; ++t)
    mean.add(static_cast<Term>(t), sum.get(static_cast<Term>(t)) * inv);
  for (Term t : {Term::Diffuse, Term::Specular})
    for (int g = 0; g < groups; ++g) mean.addGroup(t, g, sum.groupTerms(t)[g] * inv);

  DataSample data = layout_.needsDataRay() ? dataSample(x, y) : DataSample{};
  // The film's pixel filter is a box: every sample weighs 1/samples, for beauty and ids alike.
  const CryptoPixel crypto = layout_.needsCrypto() ? cryptoPixel(hits, inv) : CryptoPixel{};
  film_.store(x, y, mean, coverage * inv, data, crypto);
}

}  // namespace pf
