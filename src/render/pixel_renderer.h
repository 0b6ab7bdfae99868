// Renders pixels: camera samples through the shading network into terms, plus the
// pixel-center data ray. A pixel is a pure function of (scene, pixel): its rays' packet
// depends only on where it sits in the frame.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "render/film.h"
#include "render/render_scene.h"

namespace pf {

struct PixelStats {
  uint64_t nonFiniteSamples = 0;  // NaN/Inf values replaced by 0
};

// What one camera sample saw: its coverage (0 or 1) and, on a hit, the instance and
// material (indices into the scene; -1 = none).
struct SampleHit {
  float coverage = 0.f;
  int instance = -1, material = -1;
};

// A ray the pixel renderer traces ahead of shading: a camera sample or a data ray.
struct PixelRay {
  Vec3 origin, direction;
  float time = 0.5f;
};

class PixelRenderer {
 public:
  PixelRenderer(const RenderScene& scene, const PassLayout& layout, Film& film);

  // Pixels x0 <= x < x1 of row y. Their camera and data rays are traced in packets of
  // whole pixels, grouped by absolute position, so a pixel's packet (and so its bits) is
  // the same whatever tile or region it falls in.
  void renderRow(int x0, int x1, int y, PixelStats& stats) const;

 private:
  // Where the rays of pixel (x, y) cross the raster and when over the shutter, in order:
  // its camera samples, then (when the layout needs it) the pixel-center data ray;
  // raysPerPixel_ of each.
  void pixelRasters(int x, int y, float* rasterX, float* rasterY, float* times) const;
  // The camera rays through n raster positions at their times, Camera::kBatch at a time.
  void raysThrough(const float* rasterX, const float* rasterY, const float* times, int n,
                   PixelRay* out) const;
  // Shades one traced camera sample into `sample`; returns what it hit.
  SampleHit shadeSample(SampleKey pixelKey, uint32_t s, const PixelRay& ray, bool hit,
                        const SurfacePoint& point, TermSink& sample) const;
  // What a row's pixels are rendered in, made once per row rather than per pixel.
  struct Scratch {
    Scratch(int lightGroups, int raysPerPixel);
    TermSink sum, sample;
    std::vector<SampleHit> hits;  // per camera sample, for Cryptomatte
    // renderPixel()'s rays and what they found, raysPerPixel each.
    std::vector<float> rasterX, rasterY, times;
    std::vector<PixelRay> rays;
    std::vector<SurfacePoint> points;
    std::unique_ptr<bool[]> found;
  };
  // Shades and stores pixel (x, y) from its traced rays (pixelRasters() order).
  void finishPixel(int x, int y, const PixelRay* rays, const bool* hits, const SurfacePoint* points,
                   Scratch& scratch, PixelStats& stats) const;
  // Renders pixel (x, y) alone, its rays in packets of at most 16: pixels of more samples.
  void renderPixel(int x, int y, Scratch& scratch, PixelStats& stats) const;
  // Traces n <= kPacket rays as one packet.
  void traceRays(const PixelRay* rays, int n, SurfacePoint* points, bool* hits) const;
  // Counts the camera and data rays of `pixels` pixels.
  void countPixelRays(int pixels) const;

  static constexpr int kPacket = EmbreeScene::kPacketWidth;
  static constexpr int kPixelSamplesAtOnce = 16;  // jitter points drawn per call
  DataSample dataSample(bool hit, const SurfacePoint& point) const;
  // The ranked Cryptomatte ids of a pixel from its samples' hits, weighted by `weight`.
  CryptoPixel cryptoPixel(const std::vector<SampleHit>& hits, float weight) const;

  const RenderScene& scene_;
  const PassLayout& layout_;
  Film& film_;
  int samples_;
  int raysPerPixel_;  // samples, plus the data ray
  // Cryptomatte ids per instance (object, asset) and per material, hashed once.
  std::vector<float> objectIds_, assetIds_, materialIds_;
};

}  // namespace pf
