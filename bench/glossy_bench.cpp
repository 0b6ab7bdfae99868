// The glossy passes (mib_glossy_reflection on the Cornell box, a glass
// mib_glossy_refraction bunny, 16 glossy samples, the studio lat-long
// environment) at 1280x720, beside a bare Embree loop replaying the same rays
// in the same run: every camera, reflection and refraction ray the renderer
// traced, recorded untimed by shading every camera sample through a
// SceneServices that logs each ray (ray_replay.h), then traced again with
// plain rtcIntersect1.
#include <fmt/core.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>

#include <algorithm>

#include "bench_scenes.h"
#include "ray_replay.h"
#include "render/render_job.h"
#include "render/scene_builder.h"
#include "shaders/registry.h"

namespace {

pf::ParamBinding literal(pf::ParamValue v) {
  pf::ParamBinding b;
  b.value = std::move(v);
  return b;
}
pf::ParamBinding link(const std::string& node) {
  pf::ParamBinding b;
  b.connection = node;
  return b;
}
pf::ParamBinding color(float r, float g, float b) {
  return literal(pf::ParamValue::ofColor(r, g, b));
}
pf::ParamBinding scalar(float v) {
  return literal(pf::ParamValue::ofScalar(v));
}
pf::ParamBinding integer(int v) {
  return literal(pf::ParamValue::ofInteger(v));
}

// Glossy walls (16 samples) and a glass bunny (16 samples) under the studio environment.
pf::SceneDesc glossyScene(const std::string& shared, int width, int height, int samples) {
  pf::SceneDesc d = pf::bench::cornellBunny(shared, width, height, samples);
  d.environment.type = "latlong";
  d.environment.file = shared + "/envmaps/studio.exr";
  d.outputs.passes = {"beauty", "lighting"};

  pf::ShaderDesc wallsBase{"walls_base", "mib_illum_phong", {}, {}};
  wallsBase.params["ambience"] = color(1.f, 1.f, 1.f);
  wallsBase.params["ambient"] = color(0.3f, 0.3f, 0.3f);
  wallsBase.params["mode"] = integer(4);
  pf::ShaderDesc walls{"walls", "mib_glossy_reflection", {}, {}};
  walls.params["base_material"] = link("walls_base");
  walls.params["reflection_color"] = color(0.6f, 0.6f, 0.6f);
  walls.params["environment_color"] = color(0.6f, 0.6f, 0.6f);
  walls.params["samples"] = integer(16);
  walls.params["u_spread"] = scalar(0.15f);
  walls.params["v_spread"] = scalar(0.15f);
  pf::ShaderDesc glass{"glass", "mib_glossy_refraction", {}, {}};
  glass.params["refraction_color"] = color(0.95f, 0.95f, 1.f);
  glass.params["ior"] = scalar(1.5f);
  glass.params["samples"] = integer(16);
  glass.params["u_spread"] = scalar(0.1f);
  glass.params["v_spread"] = scalar(0.1f);
  d.shaders = {wallsBase, walls, glass};
  d.materials = {pf::MaterialDesc{"walls", "walls", "", {}},
                 pf::MaterialDesc{"glass", "glass", "", {}}};
  d.instances[0].material = "walls";
  d.instances[1].material = "glass";
  return d;
}

}  // namespace

int main(int argc, char** argv) {
  std::string shared = argc > 1 ? argv[1] : PASSFORGE_SHARED_DIR;
  const int width = 1280, height = 720, samples = 1;
  const int threads = tbb::info::default_concurrency();
  const int repeats = 3;

  pf::SceneDesc desc = glossyScene(shared, width, height, samples);
  pf::BuiltScene built = pf::buildScene(desc, pf::builtinShaders());

  // One render for the ray counts, the recording, then render and bare loop
  // alternately (the machine is shared: both see the same load).
  pf::RenderJobOptions options;
  options.threads = threads;
  double bestRenderCpu = 1e30;
  auto render = [&] {
    const double cpuBefore = pf::bench::processCpuSeconds();
    const double seconds = pf::renderBuiltScene(desc, built, options).stats.renderSeconds();
    bestRenderCpu = std::min(bestRenderCpu, pf::bench::processCpuSeconds() - cpuBefore);
    return seconds;
  };
  double bestRender = render();
  const pf::RayCounts counts = built.scene->rayCounts();
  auto kind = [&](pf::RayKind k) { return counts[static_cast<size_t>(k)]; };
  const uint64_t camera = kind(pf::RayKind::Camera);
  const uint64_t reflection = kind(pf::RayKind::Reflection);
  const uint64_t refraction = kind(pf::RayKind::Refraction);
  const uint64_t perFrame = camera + reflection + refraction + kind(pf::RayKind::Shadow) +
                            kind(pf::RayKind::Occlusion) + kind(pf::RayKind::Data) +
                            kind(pf::RayKind::FinalGather);

  pf::bench::RayBatches rays;
  tbb::task_arena(threads).execute(
      [&] { rays = pf::bench::recordFrame(*built.scene, samples, false); });
  const uint64_t replayed = pf::bench::rayCount(rays);
  if (replayed != perFrame) {
    fmt::print(stderr, "recorded rays differ from the render's: {} vs {}\n", replayed, perFrame);
    return 1;
  }

  double bestBare = 1e30, bestHitPoints = 1e30;
  for (int i = 0; i < repeats; ++i) {
    if (i > 0) bestRender = std::min(bestRender, render());
    bestBare =
        std::min(bestBare, pf::bench::replayRays(built.scene->embree().handle(), rays, threads));
    bestHitPoints =
        std::min(bestHitPoints, pf::bench::replayRaysWithHitPoints(*built.scene, rays, threads));
  }

  const double renderMrays = static_cast<double>(perFrame) / bestRender / 1e6;
  const double bareMrays = static_cast<double>(perFrame) / bestBare / 1e6;
  fmt::print(
      "glossy passes, Cornell box (mib_glossy_reflection) + glass bunny (mib_glossy_refraction) "
      "+ studio.exr, {}x{}, {} camera sample/pixel, 16 glossy samples, {} threads, best of {}\n",
      width, height, samples, threads, repeats);
  fmt::print("  rays per frame        {} (camera {}, reflection {}, refraction {})\n", perFrame,
             camera, reflection, refraction);
  fmt::print("  passforge render      {:.3f} s  {:.2f} Mrays/s\n", bestRender, renderMrays);
  fmt::print("  passforge render CPU  {:.3f} s (all threads)\n", bestRenderCpu);
  fmt::print("  bare Embree replay    {:.3f} s  {:.2f} Mrays/s\n", bestBare, bareMrays);
  fmt::print("  ratio passforge/bare  {:.2f}\n", renderMrays / bareMrays);
  fmt::print(
      "  replay + hit points   {:.3f} s  (the ratio with shaders that cost nothing: {:.2f})\n",
      bestHitPoints, bestBare / bestHitPoints);
  return 0;
}
