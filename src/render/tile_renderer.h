// Splits the data window into tiles and renders them in parallel with oneTBB.
// Pixels are pure functions of the scene, so the image is bit-identical for
// any thread count and tile order.
#pragma once

#include <cstdint>
#include <functional>

#include "render/film.h"
#include "render/pixel_renderer.h"

namespace pf {

struct Region {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1) in full-frame pixels
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

struct TileRenderSettings {
  int threads = 0;  // 0 = all cores
  int tileSize = 32;
  bool reverseOrder = false;  // for tests: tile order must not matter
};

struct TileRenderResult {
  uint64_t nonFiniteSamples = 0;
  size_t tiles = 0;
};

// `onPixelsDone(n)` is called from worker threads after each row of a tile (n pixels), so
// progress moves within a slow tile too.
TileRenderResult renderTiles(const PixelRenderer& renderer, const Region& region,
                             const TileRenderSettings& settings,
                             const std::function<void(size_t)>& onPixelsDone);

}  // namespace pf
