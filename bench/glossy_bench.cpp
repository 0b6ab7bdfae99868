// The glossy passes (mib_glossy_reflection on the Cornell box, a glass
// mib_glossy_refraction bunny, 16 glossy samples, the studio lat-long
// environment) at 1280x720, beside a bare Embree loop tracing the same rays
// in the same run. The same rays: camera rays are regenerated with the
// renderer's jitter; the secondary rays are recorded once by shading every
// camera sample through a SceneServices that logs each traced ray (origin,
// direction, tfar) before handing it to the scene, then replayed untouched.
#include <fmt/core.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cstdlib>

#include "bench_scenes.h"
#include "core/sampler.h"
#include "forwarding_services.h"
#include "render/render_job.h"
#include "render/scene_builder.h"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct RecordedRay {
  pf::Vec3 origin, direction;
  float tfar;
};

// Delegates everything to the scene and logs the rays trace() and probe() shoot.
class RecordingServices final : public pf::bench::ForwardingServices {
 public:
  explicit RecordingServices(const pf::RenderScene& scene) : ForwardingServices(scene) {}

  pf::TraceResult trace(const pf::ShadingContext& from, const pf::Vec3& dir, pf::RayKind kind,
                        float maxDistance, uint64_t sampleId) const override {
    int reflection = from.reflectionDepth + (kind == pf::RayKind::Reflection ? 1 : 0);
    int refraction = from.refractionDepth + (kind == pf::RayKind::Refraction ? 1 : 0);
    // RenderScene::trace shoots no ray past the trace depth.
    if (reflection <= scene_.maxReflectionDepth() && refraction <= scene_.maxRefractionDepth())
      rays_.local().push_back({from.spawnOrigin(dir), dir, maxDistance});
    return scene_.trace(from, dir, kind, maxDistance, sampleId);
  }
  bool probe(const pf::Vec3& origin, const pf::Vec3& dir, float tnear, float tfar, float time,
             pf::RayKind kind, pf::ProbeHit& out) const override {
    rays_.local().push_back({origin, dir, tfar});
    return scene_.probe(origin, dir, tnear, tfar, time, kind, out);
  }
  bool occluded(const pf::Vec3& origin, const pf::Vec3& dir, float maxDistance,
                float time) const override {
    ++shadowRays_.local();  // none in this scene (no lights); counted to be sure
    return scene_.occluded(origin, dir, maxDistance, time);
  }

  std::vector<RecordedRay> takeRays() {
    std::vector<RecordedRay> all;
    for (auto& local : rays_) all.insert(all.end(), local.begin(), local.end());
    return all;
  }
  uint64_t shadowRays() const {
    uint64_t n = 0;
    for (uint64_t v : shadowRays_) n += v;
    return n;
  }

 private:
  mutable tbb::enumerable_thread_specific<std::vector<RecordedRay>> rays_;
  mutable tbb::enumerable_thread_specific<uint64_t> shadowRays_{0};
};

// Shades every camera sample as PixelRenderer does, through the recorder.
std::vector<RecordedRay> recordSecondaryRays(const pf::RenderScene& scene, int width, int height,
                                             int samples, uint64_t& shadowRays) {
  RecordingServices recorder(scene);
  tbb::parallel_for(0, height, [&](int y) {
    pf::TermSink sink(static_cast<int>(scene.lightGroups().size()));
    for (int x = 0; x < width; ++x)
      for (int s = 0; s < samples; ++s) {
        pf::SampleKey pixelKey = pf::SampleKey::forPixel(x, y);
        pf::Vec2 j =
            pf::sample2D(pixelKey.with(pf::SamplePurpose::PixelFilter), static_cast<uint32_t>(s));
        pf::CameraRay ray =
            scene.camera().generate(static_cast<float>(x) + j.x, static_cast<float>(y) + j.y);
        pf::ShadingContext ctx(recorder, pixelKey, static_cast<uint32_t>(s));
        sink.clear();
        ctx.setTermSink(&sink);
        if (scene.intersect(ray.origin, ray.direction, 0.f, 0.f, 0.5f, pf::RayKind::Camera,
                            ctx.hit))
          scene.shadeSurface(ctx);
      }
  });
  shadowRays = recorder.shadowRays();
  return recorder.takeRays();
}

double bareEmbreeSeconds(const pf::RenderScene& scene, int width, int height, int samples,
                         const std::vector<RecordedRay>& secondary, int threads) {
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
      }
    });
    tbb::parallel_for(tbb::blocked_range<size_t>(0, secondary.size(), 4096),
                      [&](const tbb::blocked_range<size_t>& range) {
                        pf::RayHitRecord rec;
                        for (size_t i = range.begin(); i != range.end(); ++i) {
                          const RecordedRay& r = secondary[i];
                          embree.intersect(r.origin, r.direction, 0.f, r.tfar, 0.5f, rec);
                        }
                      });
  });
  return secondsSince(start);
}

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
  double bestRender = pf::renderBuiltScene(desc, built, options).stats.renderSeconds();
  const pf::RayCounts counts = built.scene->rayCounts();
  auto kind = [&](pf::RayKind k) { return counts[static_cast<size_t>(k)]; };
  const uint64_t camera = kind(pf::RayKind::Camera);
  const uint64_t reflection = kind(pf::RayKind::Reflection);
  const uint64_t refraction = kind(pf::RayKind::Refraction);
  const uint64_t perFrame = camera + reflection + refraction + kind(pf::RayKind::Shadow) +
                            kind(pf::RayKind::Occlusion) + kind(pf::RayKind::Data) +
                            kind(pf::RayKind::FinalGather);

  uint64_t recordedShadow = 0;
  std::vector<RecordedRay> secondary;
  tbb::task_arena(threads).execute([&] {
    secondary = recordSecondaryRays(*built.scene, width, height, samples, recordedShadow);
  });
  const uint64_t replayed = static_cast<uint64_t>(width) * height * samples + secondary.size();
  if (secondary.size() != reflection + refraction || recordedShadow != 0 || replayed != perFrame) {
    fmt::print(stderr, "recorded rays differ from the render's: {} secondary vs {} + {}\n",
               secondary.size(), reflection, refraction);
    return 1;
  }

  double bestBare = 1e30;
  for (int i = 0; i < repeats; ++i) {
    if (i > 0)
      bestRender =
          std::min(bestRender, pf::renderBuiltScene(desc, built, options).stats.renderSeconds());
    bestBare = std::min(
        bestBare, bareEmbreeSeconds(*built.scene, width, height, samples, secondary, threads));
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
  fmt::print("  bare Embree loop      {:.3f} s  {:.2f} Mrays/s\n", bestBare, bareMrays);
  fmt::print("  ratio passforge/bare  {:.2f}\n", renderMrays / bareMrays);
  return 0;
}
