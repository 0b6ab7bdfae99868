// Renders one pixel: camera samples through the shading network into terms,
// plus the pixel-center data ray. Pure function of (scene, pixel).
#pragma once

#include <cstdint>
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

class PixelRenderer {
 public:
  PixelRenderer(const RenderScene& scene, const PassLayout& layout, Film& film);

  void render(int x, int y, PixelStats& stats) const;

 private:
  // Adds one camera sample's terms to `sample`; returns what it hit.
  SampleHit renderSample(int x, int y, uint32_t s, TermSink& sample, PixelStats& stats) const;
  DataSample dataSample(int x, int y) const;
  // The ranked Cryptomatte ids of a pixel from its samples' hits, weighted by `weight`.
  CryptoPixel cryptoPixel(const std::vector<SampleHit>& hits, float weight) const;

  const RenderScene& scene_;
  const PassLayout& layout_;
  Film& film_;
  // Cryptomatte ids per instance (object, asset) and per material, hashed once.
  std::vector<float> objectIds_, assetIds_, materialIds_;
};

}  // namespace pf
