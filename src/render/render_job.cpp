// One render from a parsed scene to an in-memory multilayer image.
#include "render/render_job.h"

#include <fmt/core.h>
#include <tbb/info.h>

#include <chrono>
#include <cmath>

#include "core/error.h"
#include "core/progress.h"
#include "io/cryptomatte.h"
#include "passes/black_passes.h"
#include "passes/default_recipe.h"
#include "passes/pass_layout.h"
#include "render/render_memory.h"

namespace pf {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

Region validRegion(const SceneDesc& desc, const std::optional<Region>& requested) {
  Region full{0, 0, desc.options.width, desc.options.height};
  if (!requested) return full;
  const Region& r = *requested;
  if (r.x0 < 0 || r.y0 < 0 || r.x1 > full.x1 || r.y1 > full.y1 || r.x0 >= r.x1 || r.y0 >= r.y1)
    throw InputError(
        fmt::format("region {} {} {} {} is not inside the {}x{} frame (X0 Y0 X1 Y1, "
                    "exclusive upper bounds)",
                    r.x0, r.y0, r.x1, r.y1, full.x1, full.y1));
  return r;
}

// fps as EXR's rational: whole rates exactly, NTSC rates as n*1000/1001, else in 1/1000.
std::array<int, 2> framesPerSecond(float fps) {
  const double rounded = std::round(fps);
  if (std::fabs(fps - rounded) < 1e-4) return {static_cast<int>(rounded), 1};
  const double ntsc = std::round(fps * 1.001);
  if (std::fabs(fps - ntsc * 1000.0 / 1001.0) < 1e-3) return {static_cast<int>(ntsc) * 1000, 1001};
  return {static_cast<int>(std::lround(fps * 1000.0)), 1000};
}

void addMetadata(RenderImage& image, const SceneDesc& desc, const BuiltScene& built,
                 const RenderStats& stats) {
  ImageMetadata& md = image.metadata;
  const Camera& cam = built.scene->camera();
  md.strings["software"] = "passforge " PASSFORGE_VERSION;
  md.matrices["worldToCamera"] = cam.worldToCamera();
  md.matrices["worldToNDC"] = cam.worldToNdc();
  md.strings["passforge/scene"] = desc.file;
  md.strings["passforge/sceneHash"] = desc.sceneHash;
  md.ints["passforge/frame"] = static_cast<int>(std::lround(desc.frame));
  md.rationals["framesPerSecond"] = framesPerSecond(desc.options.fps);
  if (desc.options.motionBlur.enabled) {
    md.floats["passforge/shutterOpen"] = desc.options.motionBlur.shutterOpen;
    md.floats["passforge/shutterClose"] = desc.options.motionBlur.shutterClose;
  }
  md.strings["passforge/camera/projection"] = desc.camera.projection;
  md.floats["passforge/camera/fov"] = desc.camera.fovDegrees;
  md.ints["passforge/samples"] = desc.options.samples;
  md.ints["passforge/maxReflectionDepth"] = desc.options.maxReflectionDepth;
  md.ints["passforge/maxRefractionDepth"] = desc.options.maxRefractionDepth;
  md.ints["passforge/shadows"] = desc.options.shadows ? 1 : 0;
  md.ints["passforge/finalGather"] = desc.options.finalGather.enabled ? 1 : 0;
  md.strings["passforge/ocioConfig"] = built.color->configPath();
  md.strings["passforge/workingSpace"] = built.color->workingSpace();
  md.strings["passforge/recipe"] = defaultRecipeJson(lightingLayerNames(image.layers));
  md.ints["passforge/nonFinite"] = static_cast<int>(stats.nonFiniteSamples);
  md.floats["passforge/renderSeconds"] = static_cast<float>(stats.renderSeconds());
}

// cryptomatte/<key>/... for each Cryptomatte pass written. The manifest lists every name
// of the scene, seen or not, so tiles of one frame carry the same one (merge keeps it).
// Distinct names that share an id are warned about, once per type.
void addCryptomatteTypes(RenderImage& image, const PassLayout& layout, const RenderScene& scene,
                         std::vector<std::string>& warnings) {
  for (CryptoKind kind : layout.cryptoKinds()) {
    std::vector<std::string> names;
    if (kind == CryptoKind::Material)
      for (const RenderMaterial& m : scene.materials()) names.push_back(m.name);
    else
      for (const RenderInstance& i : scene.instances())
        names.push_back(kind == CryptoKind::Object ? i.name : i.asset);
    addCryptomatteMetadata(image.metadata, cryptoTypeName(kind), names);
    const std::string collisions =
        cryptomatteCollisionWarning(cryptoTypeName(kind), cryptomatteCollisions(names));
    if (!collisions.empty()) warnings.push_back(collisions);
  }
}

}  // namespace

RenderJobResult renderBuiltScene(const SceneDesc& desc, const BuiltScene& built,
                                 const RenderJobOptions& options) {
  RenderJobResult result;
  const RenderScene& scene = *built.scene;
  Region region = validRegion(desc, options.region);

  PassLayoutRequest request{desc.outputs.passes, desc.outputs.pixelTypes, scene.lightGroups(),
                            desc.outputs.cryptoDepth};
  PassLayout layout = PassLayout::resolve(request);
  checkRenderMemory(estimateRenderMemory(layout, region.width(), region.height()), region.width(),
                    region.height());
  Film film(layout, region.x0, region.y0, region.width(), region.height());
  PixelRenderer pixels(scene, layout, film);

  TileRenderSettings tiles{options.threads, desc.options.tileSize, options.reverseTileOrder};
  const size_t pixelCount = size_t(region.width()) * size_t(region.height());
  ProgressReporter progress("render", pixelCount, options.progress, "pixels");
  progress.setCallback(options.onProgress);
  // The scene counts rays over its lifetime; report only this render's.
  const RayCounts raysBefore = scene.rayCounts();
  auto start = Clock::now();
  TileRenderResult rendered =
      renderTiles(pixels, region, tiles, [&](size_t n) { progress.advance(n); });
  progress.finish();

  RenderStats& stats = result.stats;
  stats.phases.push_back({"render", secondsSince(start)});
  stats.rays = scene.rayCounts();
  for (size_t k = 0; k < stats.rays.size(); ++k) stats.rays[k] -= raysBefore[k];
  stats.nonFiniteSamples = rendered.nonFiniteSamples;
  stats.triangles = built.triangles;
  stats.instances = scene.instances().size();
  stats.lights = scene.lights().size();
  stats.tiles = rendered.tiles;
  stats.width = region.width();
  stats.height = region.height();
  stats.samples = desc.options.samples;
  stats.threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();

  for (const std::string& name : layout.unwrittenLightingPasses()) {
    const PassDef* def = findBuiltinPass(name);
    if (def && film.termWasNonzero(def->term))
      result.warnings.push_back("pass '" + name +
                                "' contributes to beauty but is not written: the written "
                                "lighting passes will not add up to beauty");
  }

  RenderImage& image = result.image;
  image.displayWindow = Box2i::fromOriginSize(0, 0, desc.options.width, desc.options.height);
  image.dataWindow = Box2i::fromOriginSize(region.x0, region.y0, region.width(), region.height());
  image.layers = film.takeLayers();
  if (options.dropBlackPasses) {
    const std::vector<std::string> droppable =
        passesDroppableWhenBlack(layout, desc.outputs.passes);
    if (region.x0 == 0 && region.y0 == 0 && region.x1 == desc.options.width &&
        region.y1 == desc.options.height) {
      result.droppedBlackPasses = dropBlackLayers(image.layers, droppable);
    } else if (!droppable.empty()) {
      std::string names;
      for (const std::string& n : droppable) names += (names.empty() ? "" : ",") + n;
      image.metadata.strings[kDropIfBlackAttribute] = names;
    }
  }
  image.colorInteropId = built.color->colorInteropId();
  addMetadata(image, desc, built, stats);
  addCryptomatteTypes(image, layout, scene, result.warnings);
  return result;
}

RenderJobResult runRenderJob(const SceneDesc& desc, const RenderJobOptions& options,
                             const ShaderRegistry& shaders) {
  auto start = Clock::now();
  BuiltScene built = buildScene(desc, shaders);
  double buildSeconds = secondsSince(start);
  RenderJobResult result = renderBuiltScene(desc, built, options);
  result.stats.phases.insert(result.stats.phases.begin(), {"build", buildSeconds});
  return result;
}

}  // namespace pf
