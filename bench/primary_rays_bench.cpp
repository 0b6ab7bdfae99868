// Primary rays + data passes on the Cornell box with the bunny, beside a bare
// Embree loop replaying the same rays in the same run: the renderer's jittered
// camera rays and pixel-centre data rays, recorded untimed (ray_replay.h) and
// traced again with plain rtcIntersect1.
#include <fmt/core.h>
#include <tbb/info.h>

#include <algorithm>

#include "bench_scenes.h"
#include "ray_replay.h"
#include "render/render_job.h"
#include "render/scene_builder.h"
#include "shaders/registry.h"

int main(int argc, char** argv) {
  std::string shared = argc > 1 ? argv[1] : PASSFORGE_SHARED_DIR;
  int width = 1280, height = 720, samples = 4;
  int threads = tbb::info::default_concurrency();
  const int repeats = 3;

  pf::SceneDesc desc = pf::bench::cornellBunny(shared, width, height, samples);
  desc.outputs.passes = {"beauty", "data"};
  pf::BuiltScene built = pf::buildScene(desc, pf::builtinShaders());

  const pf::bench::RayBatches rays = pf::bench::recordFrame(*built.scene, samples, true);
  const uint64_t perFrame = pf::bench::rayCount(rays);
  double bestRender = 1e30, bestBare = 1e30, bestRenderCpu = 1e30, bestHitPoints = 1e30;
  for (int i = 0; i < repeats; ++i) {
    const pf::RayCounts before = built.scene->rayCounts();
    const double cpuBefore = pf::bench::processCpuSeconds();
    pf::RenderJobResult r = pf::renderBuiltScene(desc, built, pf::RenderJobOptions{});
    bestRenderCpu = std::min(bestRenderCpu, pf::bench::processCpuSeconds() - cpuBefore);
    bestRender = std::min(bestRender, r.stats.renderSeconds());
    uint64_t traced = 0;
    const pf::RayCounts after = built.scene->rayCounts();
    for (size_t k = 0; k < after.size(); ++k) traced += after[k] - before[k];
    if (traced != perFrame) {
      fmt::print(stderr, "ray counts differ: render {} recorded {}\n", traced, perFrame);
      return 1;
    }
    bestBare =
        std::min(bestBare, pf::bench::replayRays(built.scene->embree().handle(), rays, threads));
    bestHitPoints =
        std::min(bestHitPoints, pf::bench::replayRaysWithHitPoints(*built.scene, rays, threads));
  }
  double renderMrays = static_cast<double>(perFrame) / bestRender / 1e6;
  double bareMrays = static_cast<double>(perFrame) / bestBare / 1e6;
  fmt::print(
      "primary rays + data passes, Cornell box + bunny, {}x{}, {} spp + 1 data ray, "
      "{} threads, best of {}\n",
      width, height, samples, threads, repeats);
  fmt::print("  rays per frame        {}\n", perFrame);
  fmt::print("  passforge render      {:.3f} s  {:.2f} Mrays/s\n", bestRender, renderMrays);
  fmt::print("  passforge render CPU  {:.3f} s (all threads)\n", bestRenderCpu);
  fmt::print("  bare Embree replay    {:.3f} s  {:.2f} Mrays/s\n", bestBare, bareMrays);
  fmt::print("  ratio passforge/bare  {:.2f}\n", renderMrays / bareMrays);
  fmt::print(
      "  replay + hit points   {:.3f} s  (the ratio with shaders that cost nothing: {:.2f})\n",
      bestHitPoints, bestBare / bestHitPoints);
  return 0;
}
