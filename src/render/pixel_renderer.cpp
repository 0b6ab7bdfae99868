// Renders pixels: their camera and data rays traced in packets of whole pixels, then each
// camera sample through the shading network into terms.
#include "render/pixel_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "io/cryptomatte.h"

#include "render/motion_vectors.h"

namespace pf {

PixelRenderer::PixelRenderer(const RenderScene& scene, const PassLayout& layout, Film& film)
    : scene_(scene),
      layout_(layout),
      film_(film),
      samples_(scene.options().samples),
      raysPerPixel_(scene.options().samples + (layout.needsDataRay() ? 1 : 0)) {
  if (!layout.needsCrypto()) return;
  for (const RenderInstance& i : scene.instances()) {
    objectIds_.push_back(cryptomatteId(i.name));
    assetIds_.push_back(cryptomatteId(i.asset));
  }
  for (const RenderMaterial& m : scene.materials()) materialIds_.push_back(cryptomatteId(m.name));
}

void PixelRenderer::pixelRasters(int x, int y, float* rasterX, float* rasterY, float* times) const {
  const SampleKey pixelKey = SampleKey::forPixel(x, y);
  const SamplePattern2D filter(pixelKey.with(SamplePurpose::PixelFilter));
  Vec2 jitter[kPixelSamplesAtOnce];
  for (int first = 0; first < samples_; first += kPixelSamplesAtOnce) {
    const int count = std::min(kPixelSamplesAtOnce, samples_ - first);
    filter.points(static_cast<uint32_t>(first), count, jitter);
    for (int k = 0; k < count; ++k) {
      const uint32_t s = static_cast<uint32_t>(first + k);
      // Over the shutter, stratified across the pixel's samples like the jitter.
      times[s] =
          scene_.motionBlurred() ? sample1D(pixelKey.with(SamplePurpose::ShutterTime), s) : 0.5f;
      rasterX[s] = static_cast<float>(x) + jitter[k].x;
      rasterY[s] = static_cast<float>(y) + jitter[k].y;
    }
  }
  if (raysPerPixel_ > samples_) {
    // The middle of the pixel and of the shutter, so ids, depth and positions are of one
    // instant.
    times[samples_] = 0.5f;
    rasterX[samples_] = static_cast<float>(x) + 0.5f;
    rasterY[samples_] = static_cast<float>(y) + 0.5f;
  }
}

void PixelRenderer::raysThrough(const float* rasterX, const float* rasterY, const float* times,
                                int n, PixelRay* out) const {
  CameraRay rays[Camera::kBatch];
  for (int first = 0; first < n; first += Camera::kBatch) {
    const int count = std::min(Camera::kBatch, n - first);
    scene_.cameraRays(rasterX + first, rasterY + first, times + first, count, rays);
    for (int k = 0; k < count; ++k)
      out[first + k] = PixelRay{rays[k].origin, rays[k].direction, times[first + k]};
  }
}

SampleHit PixelRenderer::shadeSample(SampleKey pixelKey, uint32_t s, const PixelRay& ray, bool hit,
                                     const SurfacePoint& point, TermSink& sample) const {
  if (!hit) {
    ShadingContext ctx(scene_, pixelKey, s);  // no term sink: the environment writes none
    ctx.hit.time = ray.time;
    ctx.hit.I = ray.direction;
    const Color env = scene_.cameraEnvironmentAt(ctx);
    sample.add(Term::Background, Color(env.r, env.g, env.b, 0.f));
    return SampleHit{};
  }
  ShadingContext ctx(scene_, pixelKey, s, point);
  ctx.setTermSink(&sample);
  const SampleHit result{1.f, ctx.hit.instance, ctx.hit.material};
  // The pixel's footprint on the surface, stretched at grazing angles (the
  // geometric mean of the two axes of the projected pixel).
  ctx.hit.footprint =
      scene_.camera().pixelWidthAt(ctx.hit.t) / std::sqrt(std::max(std::abs(ctx.hit.dotNd), 0.05f));
  bool decomposed = false;
  Color color = scene_.shadeSurface(ctx, &decomposed);
  if (!decomposed) sample.add(Term::Emission, Color(color.r, color.g, color.b, 1.f));
  return result;
}

DataSample PixelRenderer::dataSample(bool hit, const SurfacePoint& point) const {
  DataSample d;
  if (!hit) return d;
  d.hit = true;
  d.depth = -transformPoint(scene_.camera().worldToCamera(), point.P).z;
  d.normal = point.N;
  d.position = point.P;
  d.uv = point.uv;
  d.instanceId = point.instance + 1;
  d.materialId = point.material + 1;
  if (layout_.needsMotion()) {
    d.motion = screenMotion(scene_, point, MotionDirection::Forward);
    d.motionBack = screenMotion(scene_, point, MotionDirection::Backward);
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

PixelRenderer::Scratch::Scratch(int lightGroups, int raysPerPixel)
    : sum(lightGroups),
      sample(lightGroups),
      rasterX(static_cast<size_t>(raysPerPixel)),
      rasterY(static_cast<size_t>(raysPerPixel)),
      times(static_cast<size_t>(raysPerPixel)),
      rays(static_cast<size_t>(raysPerPixel)),
      points(static_cast<size_t>(raysPerPixel)),
      found(new bool[static_cast<size_t>(raysPerPixel)]) {}

void PixelRenderer::finishPixel(int x, int y, const PixelRay* rays, const bool* hits,
                                const SurfacePoint* points, Scratch& scratch,
                                PixelStats& stats) const {
  const uint32_t samples = static_cast<uint32_t>(samples_);
  const SampleKey pixelKey = SampleKey::forPixel(x, y);
  TermSink& sum = scratch.sum;
  TermSink& sample = scratch.sample;
  sum.clear();
  float coverage = 0.f;
  scratch.hits.clear();
  for (uint32_t s = 0; s < samples; ++s) {
    sample.clear();
    const SampleHit hit = shadeSample(pixelKey, s, rays[s], hits[s], points[s], sample);
    coverage += hit.coverage;
    if (layout_.needsCrypto()) scratch.hits.push_back(hit);
    // No NaN/Inf reaches a pass: such channels count and add 0.
    stats.nonFiniteSamples += sum.addFinite(sample);
  }
  // Average: every term (and group term) by 1/samples.
  const float inv = 1.f / static_cast<float>(samples);
  sum.scale(inv);

  const DataSample data =
      raysPerPixel_ > samples_ ? dataSample(hits[samples_], points[samples_]) : DataSample{};
  // The film's pixel filter is a box: every sample weighs 1/samples, for beauty and ids alike.
  const CryptoPixel crypto = layout_.needsCrypto() ? cryptoPixel(scratch.hits, inv) : CryptoPixel{};
  film_.store(x, y, sum, coverage * inv, data, crypto);
}

void PixelRenderer::renderPixel(int x, int y, Scratch& scratch, PixelStats& stats) const {
  const int n = raysPerPixel_;
  pixelRasters(x, y, scratch.rasterX.data(), scratch.rasterY.data(), scratch.times.data());
  raysThrough(scratch.rasterX.data(), scratch.rasterY.data(), scratch.times.data(), n,
              scratch.rays.data());
  for (int first = 0; first < n; first += kPacket)
    traceRays(&scratch.rays[first], std::min(n - first, kPacket), &scratch.points[first],
              &scratch.found[first]);
  countPixelRays(1);
  finishPixel(x, y, scratch.rays.data(), scratch.found.get(), scratch.points.data(), scratch,
              stats);
}

void PixelRenderer::renderRow(int x0, int x1, int y, PixelStats& stats) const {
  Scratch scratch(static_cast<int>(scene_.lightGroups().size()), raysPerPixel_);
  if (raysPerPixel_ > kPacket) {
    for (int x = x0; x < x1; ++x) renderPixel(x, y, scratch, stats);
    return;
  }
  // Groups of whole pixels at multiples of `group` across the frame: a group cut by the
  // span's ends is traced whole (its other pixels are not shaded, nor their rays counted).
  const int group = kPacket / raysPerPixel_;
  const int width = scene_.options().width;
  float rasterX[kPacket], rasterY[kPacket], times[kPacket];
  PixelRay rays[kPacket];
  SurfacePoint points[kPacket];
  bool hits[kPacket];
  for (int gx = x0 - (x0 % group + group) % group; gx < x1; gx += group) {
    const int begin = std::max(gx, 0), end = std::min(gx + group, width);
    for (int x = begin; x < end; ++x) {
      const int at = (x - begin) * raysPerPixel_;
      pixelRasters(x, y, &rasterX[at], &rasterY[at], &times[at]);
    }
    const int n = (end - begin) * raysPerPixel_;
    raysThrough(rasterX, rasterY, times, n, rays);
    traceRays(rays, n, points, hits);
    const int shadeBegin = std::max(begin, x0), shadeEnd = std::min(end, x1);
    countPixelRays(shadeEnd - shadeBegin);
    for (int x = shadeBegin; x < shadeEnd; ++x) {
      const int at = (x - begin) * raysPerPixel_;
      finishPixel(x, y, &rays[at], &hits[at], &points[at], scratch, stats);
    }
  }
}

void PixelRenderer::traceRays(const PixelRay* rays, int n, SurfacePoint* points, bool* hits) const {
  Vec3 origins[kPacket], dirs[kPacket];
  float times[kPacket];
  for (int i = 0; i < n; ++i) {
    origins[i] = rays[i].origin;
    dirs[i] = rays[i].direction;
    times[i] = rays[i].time;
  }
  scene_.intersectBatch(origins, dirs, times, n, 0.f, 0.f, points, hits);
}

void PixelRenderer::countPixelRays(int pixels) const {
  scene_.countRays(RayKind::Camera, pixels * samples_);
  scene_.countRays(RayKind::Data, pixels * (raysPerPixel_ - samples_));
}

}  // namespace pf
