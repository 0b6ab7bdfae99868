// Renders one pixel: camera samples through the shading network into terms,
// plus the pixel-center data ray. Pure function of (scene, pixel).
#pragma once

#include <cstdint>

#include "render/film.h"
#include "render/render_scene.h"

namespace pf {

struct PixelStats {
  uint64_t nonFiniteSamples = 0;  // NaN/Inf values replaced by 0
};

class PixelRenderer {
 public:
  PixelRenderer(const RenderScene& scene, const PassLayout& layout, Film& film);

  void render(int x, int y, PixelStats& stats) const;

 private:
  // Adds one camera sample's terms to `accum`; returns its coverage (0 or 1).
  float renderSample(int x, int y, uint32_t s, TermSink& sample, PixelStats& stats) const;
  DataSample dataSample(int x, int y) const;

  const RenderScene& scene_;
  const PassLayout& layout_;
  Film& film_;
};

}  // namespace pf
