// The occlusion pass alone (mib_amb_occlusion as every instance's material, only the
// `occlusion` pass written) on issue #14's scene: the Cornell box, the bunny (scale 4 at
// (-0.45, 0.28, 0.45)) and a 1M-triangle displaced ball (gen_bumpy.py 1000 500, scale 0.35
// at (0.33, 0.98, 0.3)), camera (0, 1, 3.9) looking at (0, 1, 0), fov 40, 1280x720, one
// camera sample per pixel; 16 and 64 probes, max_distance 0 (any-hit probes) and 0.5
// (closest-hit probes bounded by the distance).
//
// Two baselines, each in the same run as the render:
// - replay: every ray the renderer traced for the frame (camera rays and probes, recorded
//   untimed through a SceneServices wrapper; counts checked against the render's
//   statistics) traced again with bare rtcIntersect1 / rtcOccluded1 on the renderer's
//   Embree scene. Nothing of passforge runs in its timed loop.
// - embree_limit (../shared/tools/embree_limit, built beside this bench): an independent
//   bare loop with its own scene build and random numbers, pixel-centre primary rays and
//   16 cosine probes: the speed of light. Run for the 16-probe any-hit row, whose ray
//   count it matches within 0.1 %.
//
// usage: occlusion_bench [SHARED_DIR] [BUMPY_OBJ] [EMBREE_LIMIT]
//   BUMPY_OBJ defaults to <tmp>/passforge-bench-bumpy-1000x500.obj, written by
//   SHARED_DIR/scenes/gen_bumpy.py 1000 500 when missing; EMBREE_LIMIT defaults to the
//   embree_limit built with the benches ("" or "none" skips it).
#include <fmt/core.h>
#include <tbb/info.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

#include "bench_scenes.h"
#include "ray_replay.h"
#include "render/render_job.h"
#include "render/scene_builder.h"
#include "shaders/registry.h"

namespace {

namespace fs = std::filesystem;

constexpr float kSpread = 0.8f;  // the shader's default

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

pf::Mat4 scaleThenTranslate(float s, const pf::Vec3& t) {
  pf::Mat4 scale, translate;
  scale.setScale(s);
  translate.setTranslation(t);
  return scale * translate;
}

pf::SceneDesc benchScene(const std::string& shared, const std::string& bumpy, int samples,
                         float maxDistance) {
  pf::SceneDesc d = pf::bench::cornellBunny(shared, 1280, 720, 1);
  d.camera.fovDegrees = 40.f;
  for (pf::InstanceDesc& i : d.instances)
    if (i.name == "bunny") i.transform = scaleThenTranslate(4.f, pf::Vec3(-0.45f, 0.28f, 0.45f));
  pf::ObjectDesc ball;
  ball.name = "bumpy";
  ball.type = "mesh";
  ball.file = bumpy;
  d.objects.push_back(ball);
  pf::InstanceDesc ballInst;
  ballInst.name = "bumpy";
  ballInst.object = "bumpy";
  ballInst.transform = scaleThenTranslate(0.35f, pf::Vec3(0.33f, 0.98f, 0.3f));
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

struct LimitRun {
  double traceSeconds = 0.0, mrays = 0.0;
  uint64_t rays = 0;
};

// One run of embree_limit on the same scene; nothing when it cannot run.
std::optional<LimitRun> runEmbreeLimit(const std::string& binary, const std::string& shared,
                                       const std::string& bumpy) {
  const std::string cmd = fmt::format(
      "'{}' 1280 720 16 0 1 3.9 0 1 0 40 '{}/scenes/cornell/CornellBox-Original.obj' "
      "'{}/scenes/bunny/bunny.obj:4:-0.45:0.28:0.45' '{}:0.35:0.33:0.98:0.3'",
      binary, shared, shared, bumpy);
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return std::nullopt;
  std::array<char, 512> line{};
  std::string out;
  while (fgets(line.data(), static_cast<int>(line.size()), pipe.get())) out += line.data();
  LimitRun r;
  unsigned long tris = 0, primary = 0, occlusion = 0;
  double build = 0.0;
  if (std::sscanf(
          out.c_str(),
          "triangles %lu load+build %lf s trace %lf s primary %lu occlusion %lu Mrays/s %lf", &tris,
          &build, &r.traceSeconds, &primary, &occlusion, &r.mrays) != 6)
    return std::nullopt;
  r.rays = primary + occlusion;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string shared = argc > 1 ? argv[1] : PASSFORGE_SHARED_DIR;
  const std::string bumpy = bumpyObj(shared, argc > 2 ? argv[2] : "");
  const std::string limit = argc > 3 ? argv[3] : PASSFORGE_EMBREE_LIMIT;
  const bool runLimit = !limit.empty() && limit != "none";
  const int threads = tbb::info::default_concurrency();
  const int repeats = 3;

  fmt::print(
      "occlusion pass alone: Cornell box + bunny + 1M-triangle bumpy ball, 1280x720, "
      "1 camera sample/pixel, spread {}, {} threads, best of {} (alternating)\n",
      kSpread, threads, repeats);
  fmt::print("{:>7} {:>12} {:>11} {:>9} {:>8} {:>9} {:>8} {:>7} {:>9} {:>8} {:>7}\n", "probes",
             "max_dist", "rays/frame", "render s", "Mrays/s", "replay s", "Mrays/s", "ratio",
             "limit s", "Mrays/s", "ratio");
  int status = 0;
  for (float maxDistance : {0.f, 0.5f})
    for (int samples : {16, 64}) {
      pf::SceneDesc desc = benchScene(shared, bumpy, samples, maxDistance);
      pf::BuiltScene built = pf::buildScene(desc, pf::builtinShaders());
      const pf::RenderScene& scene = *built.scene;

      // The frame's rays, recorded once (untimed) after a render that counts them.
      const pf::RayCounts before = scene.rayCounts();
      pf::renderBuiltScene(desc, built, pf::RenderJobOptions{});
      const pf::RayCounts after = scene.rayCounts();
      uint64_t renderRays = 0;
      for (size_t k = 0; k < after.size(); ++k) renderRays += after[k] - before[k];
      const pf::bench::RayBatches rays = pf::bench::recordFrame(scene, 1, false);
      if (pf::bench::rayCount(rays) != renderRays) {
        fmt::print(stderr, "ray counts differ: render {} recorded {}\n", renderRays,
                   pf::bench::rayCount(rays));
        return 1;
      }

      const bool withLimit = runLimit && samples == 16 && maxDistance == 0.f;
      double bestRender = 1e30, bestReplay = 1e30;
      std::optional<LimitRun> bestLimit;
      for (int i = 0; i < repeats; ++i) {
        pf::RenderJobResult r = pf::renderBuiltScene(desc, built, pf::RenderJobOptions{});
        bestRender = std::min(bestRender, r.stats.renderSeconds());
        bestReplay =
            std::min(bestReplay, pf::bench::replayRays(scene.embree().handle(), rays, threads));
        if (withLimit) {
          std::optional<LimitRun> l = runEmbreeLimit(limit, shared, bumpy);
          if (!l) {
            fmt::print(stderr, "embree_limit did not run: {}\n", limit);
            status = 1;
          } else if (!bestLimit || l->traceSeconds < bestLimit->traceSeconds) {
            bestLimit = l;
          }
        }
      }
      const double renderMrays = static_cast<double>(renderRays) / bestRender / 1e6;
      const double replayMrays = static_cast<double>(renderRays) / bestReplay / 1e6;
      std::string limitColumns = fmt::format("{:>9} {:>8} {:>7}", "-", "-", "-");
      if (bestLimit)
        limitColumns = fmt::format("{:>9.3f} {:>8.2f} {:>7.2f}", bestLimit->traceSeconds,
                                   bestLimit->mrays, renderMrays / bestLimit->mrays);
      fmt::print("{:>7} {:>12} {:>11} {:>9.3f} {:>8.2f} {:>9.3f} {:>8.2f} {:>7.2f} {}\n", samples,
                 maxDistance > 0.f ? fmt::format("{}", maxDistance) : std::string("0 (any-hit)"),
                 renderRays, bestRender, renderMrays, bestReplay, replayMrays,
                 renderMrays / replayMrays, limitColumns);
      if (bestLimit)
        fmt::print("        embree_limit traced {} rays ({:+.2f} % of the render's)\n",
                   bestLimit->rays,
                   100.0 * (static_cast<double>(bestLimit->rays) / renderRays - 1.0));
      std::fflush(stdout);  // rows appear as they are measured, also through a pipe
    }
  fmt::print("ratio = passforge Mrays/s / baseline Mrays/s (1 = as fast as bare Embree)\n");
  return status;
}
