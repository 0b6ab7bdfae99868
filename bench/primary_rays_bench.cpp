// Primary rays + data passes on the Cornell box with the bunny, beside a bare
// Embree loop tracing the same rays (same camera, same jitter) in the same run.
#include <fmt/core.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdlib>

#include "bench_scenes.h"
#include "core/sampler.h"
#include "render/render_job.h"
#include "render/scene_builder.h"

namespace {

using Clock = std::chrono::steady_clock;

// Traces exactly the renderer's camera rays (jittered, `samples` per pixel)
// and its pixel-center data rays with plain rtcIntersect1 calls.
double bareEmbreeSeconds(const pf::RenderScene& scene, int width, int height, int samples,
                         int threads) {
  const pf::Camera& cam = scene.camera();
  const pf::EmbreeScene& embree = scene.embree();
  auto start = Clock::now();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(0, height, [&](int y) {
      pf::RayHitRecord rec;
      for (int x = 0; x < width; ++x) {
        pf::SampleKey key = pf::SampleKey::forPixel(x, y).with(pf::SamplePurpose::PixelFilter);
        for (int s = 0; s < samples; ++s) {
          pf::Vec2 j = pf::sample2D(key, static_cast<uint32_t>(s));
          pf::CameraRay r = cam.generate(static_cast<float>(x) + j.x, static_cast<float>(y) + j.y);
          embree.intersect(r.origin, r.direction, 0.f, 0.f, 0.5f, rec);
        }
        pf::CameraRay c = cam.generate(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
        embree.intersect(c.origin, c.direction, 0.f, 0.f, 0.5f, rec);
      }
    });
  });
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  std::string shared = argc > 1 ? argv[1] : PASSFORGE_SHARED_DIR;
  int width = 1280, height = 720, samples = 4;
  int threads = tbb::info::default_concurrency();
  const int repeats = 3;

  pf::SceneDesc desc = pf::bench::cornellBunny(shared, width, height, samples);
  desc.outputs.passes = {"beauty", "data"};
  pf::BuiltScene built = pf::buildScene(desc, pf::builtinShaders());

  double bestRender = 1e30, bestBare = 1e30;
  for (int i = 0; i < repeats; ++i) {
    pf::RenderJobResult r = pf::renderBuiltScene(desc, built, pf::RenderJobOptions{});
    bestRender = std::min(bestRender, r.stats.renderSeconds());
    bestBare = std::min(bestBare, bareEmbreeSeconds(*built.scene, width, height, samples, threads));
  }
  uint64_t perFrame = static_cast<uint64_t>(width) * height * (samples + 1);
  double renderMrays = static_cast<double>(perFrame) / bestRender / 1e6;
  double bareMrays = static_cast<double>(perFrame) / bestBare / 1e6;
  fmt::print(
      "primary rays + data passes, Cornell box + bunny, {}x{}, {} spp + 1 data ray, "
      "{} threads, best of {}\n",
      width, height, samples, threads, repeats);
  fmt::print("  rays per frame        {}\n", perFrame);
  fmt::print("  passforge render      {:.3f} s  {:.2f} Mrays/s\n", bestRender, renderMrays);
  fmt::print("  bare Embree loop      {:.3f} s  {:.2f} Mrays/s\n", bestBare, bareMrays);
  fmt::print("  ratio passforge/bare  {:.2f}\n", renderMrays / bareMrays);
  return 0;
}
