// One render from a parsed scene to an in-memory multilayer image.
#pragma once

#include <optional>

#include "core/progress.h"
#include "io/image_types.h"
#include "render/render_stats.h"
#include "render/scene_builder.h"
#include "render/tile_renderer.h"
#include "scene/scene_desc.h"

namespace pf {

struct RenderJobOptions {
  std::optional<Region> region;  // full-frame pixels; default the whole frame
  int threads = 0;
  bool reverseTileOrder = false;
  bool progress = false;                  // the progress bar on stderr
  ProgressCallback onProgress = nullptr;  // also told the pixels done (core/progress.h)
  // A still render to a file: lighting passes asked for only through a group and black
  // everywhere are left out (passes/black_passes.h). A --region or --tile render of part
  // of the frame cannot know; it names them in passforge/dropIfBlack for merge instead.
  bool dropBlackPasses = false;
};

struct RenderJobResult {
  RenderImage image;
  RenderStats stats;
  std::vector<std::string> warnings;
  std::vector<std::string> droppedBlackPasses;  // with dropBlackPasses
};

// Builds (timing the phase), renders and assembles layers and metadata. Before the film is
// allocated, throws InputError when its memory is over the limit (render/render_memory.h).
RenderJobResult runRenderJob(const SceneDesc& desc, const RenderJobOptions& options,
                             const ShaderRegistry& shaders);
// Renders an already built scene.
RenderJobResult renderBuiltScene(const SceneDesc& desc, const BuiltScene& built,
                                 const RenderJobOptions& options);

}  // namespace pf
