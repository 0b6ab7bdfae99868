// One render from a parsed scene to an in-memory multilayer image.
#pragma once

#include <optional>

#include "io/image_types.h"
#include "render/render_stats.h"
#include "render/tile_renderer.h"
#include "render/scene_builder.h"
#include "scene/scene_desc.h"

namespace pf {

struct RenderJobOptions {
  std::optional<Region> region;  // full-frame pixels; default the whole frame
  int threads = 0;
  bool reverseTileOrder = false;
  bool progress = false;
};

struct RenderJobResult {
  RenderImage image;
  RenderStats stats;
  std::vector<std::string> warnings;
};

// Builds (timing the phase), renders and assembles layers and metadata.
RenderJobResult runRenderJob(const SceneDesc& desc, const RenderJobOptions& options);
// Renders an already built scene.
RenderJobResult renderBuiltScene(const SceneDesc& desc, const BuiltScene& built,
                                 const RenderJobOptions& options);

}  // namespace pf
