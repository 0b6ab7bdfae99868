// The frames of a scene file rendered as `passforge render` renders them: the scene at the
// frame, the outputs checked before anything is built, the scene built once per shot (later
// frames change only what moves), rendered, then written. Shared by the render command
// (src/cmd) and the Python module (python/); printing is the caller's.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/progress.h"
#include "io/exr_writer.h"
#include "render/render_job.h"
#include "render/render_outputs.h"
#include "render/scene_builder.h"
#include "render/tile_renderer.h"
#include "scene/scene_desc.h"
#include "scene/scene_file.h"
#include "shading/registries.h"

namespace pf {

// `overrides` (--set KEY=VALUE) with --samples and --resolution ("WIDTHxHEIGHT") appended as
// options.* overrides, so they are part of the scene hash and judged like the file; 0 and ""
// add nothing. InputError for a malformed resolution or samples out of 1..65536.
std::vector<std::string> renderOptionOverrides(std::vector<std::string> overrides, int samples,
                                               const std::string& resolution);

// InputError naming `path` unless it is a scene file a render can read: a regular file
// within the scene-file limit (the mesh limit for glTF). loadRenderScene checks it first.
void checkRenderSceneFile(const std::string& path);

// The scene file at `path` with `overrides`, checked as an input (not /dev/zero, not 40 GB),
// against `registries`.
SceneFile loadRenderScene(const std::string& path, const std::vector<std::string>& overrides,
                          const SceneRegistries& registries);

struct ShotRenderSettings {
  std::string output;   // "" = outputs.exr of the scene
  std::string preview;  // "" = outputs.preview of the scene; "none" = no preview
  int threads = 0;      // 0 = every core
  std::optional<Region> region;
  std::string tile;  // "I/N": band I of N (render --tile)
  bool skipExisting = false;
  // false: render to memory only; the outputs are neither checked, created nor written.
  bool write = true;
  bool progress = false;        // the progress bar on stderr
  ProgressCallback onProgress;  // pixels done (core/progress.h)
};

struct RenderedFrame {
  int frame = 0;
  bool skipped = false;   // skipExisting found outputs.exr complete: nothing else is set
  RenderOutputs outputs;  // with settings.write
  ExrWriteOptions exrOptions;
  std::string display, view;  // the preview's OCIO display and view
  RenderJobResult result;     // stats with the parse and build phases (write adds "write")
};

class ShotRender {
 public:
  // Builds scenes with `registries.shaders` (the lights are read with the scene file).
  ShotRender(ShotRenderSettings settings, const SceneRegistries& registries);

  // Renders `frame` of `file`: the same file for every frame of a shot, unless `fresh` (a
  // scene file per frame, built from scratch). `sequence`: one of several frames (the output
  // names need a frame placeholder; every pass is kept). InputError / RuntimeError.
  RenderedFrame render(const SceneFile& file, int frame, bool sequence, bool fresh);
  // Writes the EXR and the preview of a frame rendered with settings.write.
  void write(RenderedFrame& frame) const;

 private:
  ShotRenderSettings settings_;
  ShotBuilder builder_;
  std::optional<BuiltScene> built_;
};

}  // namespace pf
