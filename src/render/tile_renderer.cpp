// Splits the data window into tiles and renders them in parallel with oneTBB.
#include "render/tile_renderer.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <vector>

namespace pf {

TileRenderResult renderTiles(const PixelRenderer& renderer, const Region& region,
                             const TileRenderSettings& settings,
                             const std::function<void(size_t)>& onPixelsDone) {
  std::vector<Region> tiles;
  for (int y = region.y0; y < region.y1; y += settings.tileSize)
    for (int x = region.x0; x < region.x1; x += settings.tileSize)
      tiles.push_back(Region{x, y, std::min(x + settings.tileSize, region.x1),
                             std::min(y + settings.tileSize, region.y1)});
  if (settings.reverseOrder) std::reverse(tiles.begin(), tiles.end());

  tbb::enumerable_thread_specific<PixelStats> stats;
  int threads = settings.threads > 0 ? settings.threads : tbb::task_arena::automatic;
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(size_t(0), tiles.size(), [&](size_t i) {
      const Region& t = tiles[i];
      PixelStats& local = stats.local();
      for (int y = t.y0; y < t.y1; ++y) {
        renderer.renderRow(t.x0, t.x1, y, local);
        if (onPixelsDone) onPixelsDone(static_cast<size_t>(t.width()));
      }
    });
  });

  TileRenderResult result;
  result.tiles = tiles.size();
  for (const PixelStats& s : stats) result.nonFiniteSamples += s.nonFiniteSamples;
  return result;
}

}  // namespace pf
