// Shading throughput: the Cornell box + bunny under three lights (a 16-sample
// area light, a point and a spot light), rendered with the MTL phong
// materials, beside a bare Embree loop replaying the same rays in the same run:
// every camera, data and shadow ray the renderer traced, recorded untimed
// (ray_replay.h) and traced again with plain rtcIntersect1 / rtcOccluded1.
#include <fmt/core.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include "bench_scenes.h"
#include "ray_replay.h"
#include "render/render_job.h"
#include "render/scene_builder.h"
#include "shaders/registry.h"

namespace {

// The three lights: the ceiling lamp as a 16-sample rect light, a point fill
// and a spot on the bunny.
void addLights(pf::SceneDesc& d) {
  using V = pf::ParamValue;
  pf::LightDesc ceiling;
  ceiling.name = "ceiling";
  ceiling.type = "rect";
  ceiling.set("position", V::ofVector(-0.005f, 1.97f, -0.03f))
      .set("u_axis", V::ofVector(0.47f, 0.f, 0.f))
      .set("v_axis", V::ofVector(0.f, 0.f, 0.38f))
      .set("color", V::ofColor(1.f, 0.85f, 0.7f, 1.f))
      .set("samples", V::ofInteger(16));
  pf::LightDesc fill;
  fill.name = "fill";
  fill.type = "point";
  fill.set("position", V::ofVector(0.6f, 1.5f, 0.8f)).set("intensity", V::ofScalar(0.3f));
  pf::LightDesc spot;
  spot.name = "spot";
  spot.type = "spot";
  spot.set("position", V::ofVector(-0.7f, 1.8f, 0.9f))
      .set("direction", V::ofVector(0.45f, -1.5f, -0.65f))
      .set("cone", V::ofScalar(40.f))
      .set("penumbra", V::ofScalar(8.f))
      .set("intensity", V::ofScalar(0.5f));
  d.lights = {ceiling, fill, spot};
}

}  // namespace

int main(int argc, char** argv) {
  std::string shared = argc > 1 ? argv[1] : PASSFORGE_SHARED_DIR;
  const int width = 1280, height = 720, samples = argc > 2 ? std::atoi(argv[2]) : 4;
  const int threads = tbb::info::default_concurrency();
  const int repeats = 3;

  pf::SceneDesc desc = pf::bench::cornellBunny(shared, width, height, samples);
  addLights(desc);
  desc.outputs.passes = {"beauty", "lighting", "data"};
  pf::BuiltScene built = pf::buildScene(desc, pf::builtinShaders());

  // The frame's rays, recorded once, untimed.
  const pf::bench::RayBatches rays = pf::bench::recordFrame(*built.scene, samples, true);
  const uint64_t bareRays = pf::bench::rayCount(rays);
  double bestRender = 1e30, bestBare = 1e30, bestRenderCpu = 1e30;
  pf::RenderStats stats;
  for (int i = 0; i < repeats; ++i) {
    // The render's statistics count its own rays (not the recording's).
    const double cpuBefore = pf::bench::processCpuSeconds();
    pf::RenderJobResult r = pf::renderBuiltScene(desc, built, pf::RenderJobOptions{});
    bestRenderCpu = std::min(bestRenderCpu, pf::bench::processCpuSeconds() - cpuBefore);
    if (r.stats.renderSeconds() < bestRender) {
      bestRender = r.stats.renderSeconds();
      stats = r.stats;
    }
    bestBare =
        std::min(bestBare, pf::bench::replayRays(built.scene->embree().handle(), rays, threads));
  }
  auto kind = [&](pf::RayKind k) { return stats.rays[static_cast<size_t>(k)]; };
  const uint64_t renderRays = stats.totalRays();
  if (renderRays != bareRays) {
    fmt::print(stderr, "ray counts differ: renderer {} (camera {} shadow {}), recorded {}\n",
               renderRays, kind(pf::RayKind::Camera), kind(pf::RayKind::Shadow), bareRays);
    return 1;
  }
  const double renderMrays = static_cast<double>(renderRays) / bestRender / 1e6;
  const double bareMrays = static_cast<double>(bareRays) / bestBare / 1e6;
  fmt::print(
      "shading, Cornell box + bunny, 3 lights (rect 16 samples, point, spot), {}x{}, "
      "{} spp, {} threads, best of {}\n",
      width, height, samples, threads, repeats);
  fmt::print("  rays per frame        {} (camera {}, data {}, shadow {})\n", renderRays,
             kind(pf::RayKind::Camera), kind(pf::RayKind::Data), kind(pf::RayKind::Shadow));
  fmt::print("  passforge render      {:.3f} s  {:.2f} Mrays/s  {:.2f} Msamples/s shaded\n",
             bestRender, renderMrays,
             static_cast<double>(kind(pf::RayKind::Camera)) / bestRender / 1e6);
  fmt::print("  passforge render CPU  {:.3f} s (all threads)\n", bestRenderCpu);
  fmt::print("  bare Embree replay    {:.3f} s  {:.2f} Mrays/s\n", bestBare, bareMrays);
  fmt::print("  ratio passforge/bare  {:.2f}\n", renderMrays / bareMrays);
  return 0;
}
