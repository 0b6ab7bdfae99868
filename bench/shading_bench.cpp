// Shading throughput: the Cornell box + bunny under three lights (a 16-sample
// area light, a point and a spot light), rendered with the MTL phong
// materials, beside a bare Embree loop tracing the same rays in the same run:
// the same jittered camera rays, the pixel-center data rays and the very
// shadow rays the renderer traced (recorded by re-running the shading of every
// camera sample against a scene wrapper that logs occluded() calls).
#include <fmt/core.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <vector>

#include "bench_scenes.h"
#include "core/sampler.h"
#include "forwarding_services.h"
#include "render/render_job.h"
#include "render/scene_builder.h"

namespace {

using Clock = std::chrono::steady_clock;

struct ShadowRay {
  pf::Vec3 origin, dir;
  float tfar;
};

// Forwards everything to the render scene and logs the shadow queries.
class RecordingServices final : public pf::bench::ForwardingServices {
 public:
  RecordingServices(const pf::RenderScene& scene, std::vector<ShadowRay>& log)
      : ForwardingServices(scene), log_(log) {}
  bool occluded(const pf::Vec3& o, const pf::Vec3& d, float maxDistance,
                float time) const override {
    log_.push_back({o, d, maxDistance});
    return scene_.occluded(o, d, maxDistance, time);
  }

 private:
  std::vector<ShadowRay>& log_;
};

pf::Vec2 jitter(int x, int y, int s) {
  return pf::sample2D(pf::SampleKey::forPixel(x, y).with(pf::SamplePurpose::PixelFilter),
                      static_cast<uint32_t>(s));
}

// The shadow rays the renderer traces for row y: every camera sample of the
// row shaded again, as the pixel renderer does, with the queries logged.
void recordRow(const pf::RenderScene& scene, int y, int width, int samples,
               std::vector<ShadowRay>& out) {
  out.clear();
  RecordingServices recorder(scene, out);
  const int groups = static_cast<int>(scene.lightGroups().size());
  pf::TermSink sink(groups);
  for (int x = 0; x < width; ++x)
    for (int s = 0; s < samples; ++s) {
      const pf::Vec2 j = jitter(x, y, s);
      const pf::CameraRay r =
          scene.camera().generate(static_cast<float>(x) + j.x, static_cast<float>(y) + j.y);
      pf::ShadingContext ctx(recorder, pf::SampleKey::forPixel(x, y), static_cast<uint32_t>(s));
      sink.clear();
      ctx.setTermSink(&sink);
      if (scene.intersect(r.origin, r.direction, 0.f, 0.f, 0.5f, pf::RayKind::Camera, ctx.hit))
        scene.shadeSurface(ctx);
    }
}

struct BareResult {
  double seconds = 0;
  uint64_t cameraRays = 0, dataRays = 0, shadowRays = 0;
};

// Records the shadow rays in bands of rows (untimed), then traces each band's
// camera, data and shadow rays with plain Embree calls (timed).
BareResult bareEmbree(const pf::RenderScene& scene, int width, int height, int samples,
                      int threads) {
  const pf::Camera& cam = scene.camera();
  const pf::EmbreeScene& embree = scene.embree();
  const int band = 48;
  std::vector<std::vector<ShadowRay>> rows(static_cast<size_t>(band));
  BareResult result;
  tbb::task_arena arena(threads);
  for (int y0 = 0; y0 < height; y0 += band) {
    const int y1 = std::min(height, y0 + band);
    arena.execute([&] {
      tbb::parallel_for(y0, y1, [&](int y) {
        recordRow(scene, y, width, samples, rows[static_cast<size_t>(y - y0)]);
      });
    });
    auto start = Clock::now();
    arena.execute([&] {
      tbb::parallel_for(y0, y1, [&](int y) {
        pf::RayHitRecord rec;
        for (int x = 0; x < width; ++x) {
          for (int s = 0; s < samples; ++s) {
            const pf::Vec2 j = jitter(x, y, s);
            const pf::CameraRay r =
                cam.generate(static_cast<float>(x) + j.x, static_cast<float>(y) + j.y);
            embree.intersect(r.origin, r.direction, 0.f, 0.f, 0.5f, rec);
          }
          const pf::CameraRay c =
              cam.generate(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f);
          embree.intersect(c.origin, c.direction, 0.f, 0.f, 0.5f, rec);
        }
        for (const ShadowRay& s : rows[static_cast<size_t>(y - y0)])
          embree.occluded(s.origin, s.dir, 0.f, s.tfar, 0.5f);
      });
    });
    result.seconds += std::chrono::duration<double>(Clock::now() - start).count();
    for (int y = y0; y < y1; ++y) result.shadowRays += rows[static_cast<size_t>(y - y0)].size();
  }
  result.cameraRays = static_cast<uint64_t>(width) * height * samples;
  result.dataRays = static_cast<uint64_t>(width) * height;
  return result;
}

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

  double bestRender = 1e30, bestBare = 1e30;
  pf::RenderStats stats;
  BareResult bare;
  for (int i = 0; i < repeats; ++i) {
    // The scene counts rays over its lifetime: keep this render's share.
    const pf::RayCounts before = built.scene->rayCounts();
    pf::RenderJobResult r = pf::renderBuiltScene(desc, built, pf::RenderJobOptions{});
    for (size_t k = 0; k < before.size(); ++k) r.stats.rays[k] -= before[k];
    if (r.stats.renderSeconds() < bestRender) {
      bestRender = r.stats.renderSeconds();
      stats = r.stats;
    }
    BareResult b = bareEmbree(*built.scene, width, height, samples, threads);
    if (b.seconds < bestBare) {
      bestBare = b.seconds;
      bare = b;
    }
  }
  auto kind = [&](pf::RayKind k) { return stats.rays[static_cast<size_t>(k)]; };
  const uint64_t renderRays = stats.totalRays();
  const uint64_t bareRays = bare.cameraRays + bare.dataRays + bare.shadowRays;
  if (kind(pf::RayKind::Shadow) != bare.shadowRays ||
      kind(pf::RayKind::Camera) != bare.cameraRays || renderRays != bareRays) {
    fmt::print(stderr, "ray counts differ: renderer camera {} shadow {} total {}, bare {} {} {}\n",
               kind(pf::RayKind::Camera), kind(pf::RayKind::Shadow), renderRays, bare.cameraRays,
               bare.shadowRays, bareRays);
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
  fmt::print("  bare Embree loop      {:.3f} s  {:.2f} Mrays/s\n", bestBare, bareMrays);
  fmt::print("  ratio passforge/bare  {:.2f}\n", renderMrays / bareMrays);
  return 0;
}
