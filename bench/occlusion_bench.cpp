// The occlusion pass alone (mib_amb_occlusion as every instance's material,
// only the `occlusion` pass written) on the Cornell box with the bunny and a
// 1M-triangle displaced sphere, 1280x720, 1 camera sample per pixel, for 16 and
// 64 probes with max_distance 0 (any-hit probes) and finite (closest-hit
// probes bounded by the distance), beside a bare Embree loop tracing the same
// rays in the same run.
//
// The same rays: the bare loop regenerates each camera ray with the renderer's
// jitter, takes the hit point the renderer shades (RenderScene::intersect),
// and derives every probe with the shader's own sampler calls and frame
// (ShadingContext::sample2D, spawnOrigin); only rtcOccluded1 / rtcIntersect1
// calls remain. Its probe count is checked against the render's statistics.
//
// usage: occlusion_bench [SHARED_DIR] [BUMPY_OBJ]
//   BUMPY_OBJ defaults to <tmp>/passforge-bench-bumpy-1000x500.obj, written by
//   SHARED_DIR/scenes/gen_bumpy.py 1000 500 when missing.
#include <fmt/core.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>

#include "bench_scenes.h"
#include "core/sampler.h"
#include "core/sampling.h"
#include "render/render_job.h"
#include "render/scene_builder.h"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr float kSpread = 0.8f;  // the shader's default

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string bumpyObj(const std::string& shared, const std::string& given) {
  if (!given.empty()) return given;
  fs::path path = fs::temp_directory_path() / "passforge-bench-bumpy-1000x500.obj";
  if (!fs::exists(path)) {
    const std::string cmd =
        fmt::format("python3 '{}/scenes/gen_bumpy.py' 1000 500 '{}'", shared, path.string());
    fmt::print("generating the 1M-triangle mesh: {}\n", cmd);
    if (std::system(cmd.c_str()) != 0) throw std::runtime_error("gen_bumpy.py failed");
  }
  return path.string();
}

pf::SceneDesc benchScene(const std::string& shared, const std::string& bumpy, int samples,
                         float maxDistance) {
  pf::SceneDesc d = pf::bench::cornellBunny(shared, 1280, 720, 1);
  pf::ObjectDesc ball;
  ball.name = "bumpy";
  ball.type = "mesh";
  ball.file = bumpy;
  d.objects.push_back(ball);
  pf::InstanceDesc ballInst;
  ballInst.name = "bumpy";
  ballInst.object = "bumpy";
  pf::Mat4 scale, translate;
  scale.setScale(0.32f);
  translate.setTranslation(pf::Vec3(0.42f, 0.36f, -0.35f));
  ballInst.transform = scale * translate;
  d.instances.push_back(ballInst);

  pf::ShaderDesc ao{"ao", "mib_amb_occlusion", {}, {}};
  ao.params["samples"].value = pf::ParamValue::ofInteger(samples);
  ao.params["spread"].value = pf::ParamValue::ofScalar(kSpread);
  ao.params["max_distance"].value = pf::ParamValue::ofScalar(maxDistance);
  d.shaders = {ao};
  d.materials = {pf::MaterialDesc{"ao", "ao", "", {}}};
  for (pf::InstanceDesc& i : d.instances) i.material = "ao";
  d.outputs.passes = {"occlusion"};
  return d;
}

struct BareResult {
  double seconds = 0.0;
  uint64_t cameraRays = 0, probes = 0;
};

// The renderer's rays through plain Embree calls (see the file comment).
BareResult bareEmbree(const pf::RenderScene& scene, const pf::Shader& ao, int samples,
                      float maxDistance, int threads) {
  const pf::Camera& cam = scene.camera();
  const pf::EmbreeScene& embree = scene.embree();
  const int width = scene.options().width, height = scene.options().height;
  const uint32_t n = static_cast<uint32_t>(samples);
  std::atomic<uint64_t> probes{0};
  auto start = Clock::now();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(0, height, [&](int y) {
      uint64_t rowProbes = 0;
      pf::RayHitRecord rec;
      for (int x = 0; x < width; ++x) {
        const pf::SampleKey pixel = pf::SampleKey::forPixel(x, y);
        const pf::Vec2 j = pf::sample2D(pixel.with(pf::SamplePurpose::PixelFilter), 0);
        const pf::CameraRay r =
            cam.generate(static_cast<float>(x) + j.x, static_cast<float>(y) + j.y);
        pf::ShadingContext ctx(scene, pixel, 0);
        if (!scene.intersect(r.origin, r.direction, 0.f, 0.f, 0.5f, pf::RayKind::Camera, ctx.hit))
          continue;
        const pf::SurfacePoint& hit = ctx.hit;
        pf::Vec3 t, b;
        pf::orthonormalBasis(hit.N, t, b);
        for (uint32_t i = 0; i < n; ++i) {
          const pf::Vec2 u = ctx.sample2D(ao.nodeId(), pf::SamplePurpose::Occlusion, i, n);
          pf::Vec3 d = pf::toWorld(pf::cosineHemisphere(u), t, b, hit.N);
          d = pf::normalize(hit.N * (1.f - kSpread) + d * kSpread);
          if (pf::dot(d, hit.Ng) < 0.f) continue;
          const pf::Vec3 o = ctx.spawnOrigin(d);
          if (maxDistance > 0.f)
            embree.intersect(o, d, 0.f, maxDistance, 0.5f, rec);
          else
            embree.occluded(o, d, 0.f, 0.f, 0.5f);
          ++rowProbes;
        }
      }
      probes += rowProbes;
    });
  });
  BareResult out;
  out.seconds = secondsSince(start);
  out.cameraRays = static_cast<uint64_t>(width) * static_cast<uint64_t>(height);
  out.probes = probes.load();
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string shared = argc > 1 ? argv[1] : PASSFORGE_SHARED_DIR;
  const std::string bumpy = bumpyObj(shared, argc > 2 ? argv[2] : "");
  const int threads = tbb::info::default_concurrency();
  const int repeats = 3;

  fmt::print(
      "occlusion pass alone: Cornell box + bunny + 1M-triangle bumpy sphere, 1280x720, "
      "1 camera sample/pixel, spread {}, {} threads, best of {}\n",
      kSpread, threads, repeats);
  fmt::print("{:>7} {:>12} {:>14} {:>10} {:>12} {:>10} {:>12} {:>8}\n", "samples", "max_dist",
             "probes/frame", "render s", "Mrays/s", "bare s", "bare Mrays/s", "ratio");
  for (float maxDistance : {0.f, 0.5f})
    for (int samples : {16, 64}) {
      pf::SceneDesc desc = benchScene(shared, bumpy, samples, maxDistance);
      pf::BuiltScene built = pf::buildScene(desc, pf::builtinShaders());
      const pf::Shader* ao = built.scene->shaderNamed("ao");
      double bestRender = 1e30, bestBare = 1e30;
      uint64_t renderRays = 0, renderProbes = 0;
      BareResult bare;
      for (int i = 0; i < repeats; ++i) {
        const pf::RayCounts before = built.scene->rayCounts();
        pf::RenderJobResult r = pf::renderBuiltScene(desc, built, pf::RenderJobOptions{});
        bestRender = std::min(bestRender, r.stats.renderSeconds());
        const pf::RayCounts after = built.scene->rayCounts();
        renderProbes = after[static_cast<size_t>(pf::RayKind::Occlusion)] -
                       before[static_cast<size_t>(pf::RayKind::Occlusion)];
        renderRays = 0;
        for (size_t k = 0; k < after.size(); ++k) renderRays += after[k] - before[k];
        bare = bareEmbree(*built.scene, *ao, samples, maxDistance, threads);
        bestBare = std::min(bestBare, bare.seconds);
      }
      if (bare.probes != renderProbes) {
        fmt::print(stderr, "probe counts differ: render {} bare {}\n", renderProbes, bare.probes);
        return 1;
      }
      const double renderMrays = static_cast<double>(renderRays) / bestRender / 1e6;
      const double bareMrays = static_cast<double>(bare.cameraRays + bare.probes) / bestBare / 1e6;
      fmt::print("{:>7} {:>12} {:>14} {:>10.3f} {:>12.2f} {:>10.3f} {:>12.2f} {:>8.2f}\n", samples,
                 maxDistance > 0.f ? fmt::format("{}", maxDistance) : std::string("0 (any-hit)"),
                 renderProbes, bestRender, renderMrays, bestBare, bareMrays,
                 renderMrays / bareMrays);
    }
  return 0;
}
