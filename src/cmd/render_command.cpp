// passforge render: scene file -> multilayer EXR + color-managed preview.
#include <fmt/core.h>
#include <fmt/format.h>

#include <optional>

#include "cmd/command.h"
#include "cmd/render_run.h"
#include "core/error.h"
#include "core/frame_pattern.h"
#include "core/thread_count.h"
#include "render/shot_render.h"
#include "scene/scene_file.h"
#include "shaders/registry.h"

namespace pf {
namespace {

// The frames to render: --frame, --frames, else options.frames of the scene.
std::vector<int> framesToRender(const RenderArgs& args, const OptionsDesc& options) {
  if (args.frame && !args.frames.empty()) throw InputError("give --frame or --frames, not both");
  if (args.frame) return {*args.frame};
  if (!args.frames.empty()) return parseFrameRange(args.frames, "--frames");
  const FrameRangeDesc& f = options.frames;
  if (!f.endGiven) return {f.start};
  return parseFrameRange(fmt::format("{}-{}x{}", f.start, f.end, f.step), "options.frames");
}

ShotRenderSettings shotSettings(const RenderArgs& args) {
  ShotRenderSettings settings;
  settings.output = args.output;
  settings.preview = args.preview;
  settings.threads = workerThreads(args.threads, args.quiet);
  if (!args.region.empty())
    settings.region = Region{args.region[0], args.region[1], args.region[2], args.region[3]};
  settings.tile = args.tile;
  settings.skipExisting = args.skipExisting;
  settings.progress = !args.quiet;
  return settings;
}

// Renders `frame` of `file` and writes it, printing what `passforge render` prints.
void renderFrame(ShotRender& shot, const RenderArgs& args, const SceneFile& file, int frame,
                 bool sequence, bool fresh) {
  RenderedFrame rendered = shot.render(file, frame, sequence, fresh);
  if (rendered.skipped) {
    if (!args.quiet) fmt::print("frame {}: {} is complete, skipped\n", frame, rendered.outputs.exr);
    return;
  }
  const RenderJobResult& result = rendered.result;
  for (const std::string& w : result.warnings)
    fmt::print(stderr, "passforge: warning: {}{}\n",
               sequence ? fmt::format("frame {}: ", frame) : "", w);
  shot.write(rendered);
  if (!args.quiet) {
    if (sequence) fmt::print("frame {}\n", frame);
    fmt::print("{}", result.stats.format());
    if (!result.droppedBlackPasses.empty())
      fmt::print(
          "left out black passes (nothing reached them; name one in outputs.passes to "
          "keep it): {}\n",
          fmt::join(result.droppedBlackPasses, ", "));
    fmt::print("wrote {}{}\n", rendered.outputs.exr,
               rendered.outputs.preview.empty() ? "" : " and " + rendered.outputs.preview);
  }
}

SceneFile loadScene(const std::string& path, const RenderArgs& args) {
  SceneFile file = loadRenderScene(path, renderOverrides(args), builtinRegistries());
  for (const std::string& w : file.warnings()) fmt::print(stderr, "passforge: warning: {}\n", w);
  return file;
}

// The error of one frame of several, naming it.
template <typename Error>
[[noreturn]] void rethrowForFrame(const Error& e, int frame) {
  throw Error(fmt::format("frame {}: {}", frame, e.what()));
}

}  // namespace

std::vector<std::string> renderOverrides(const RenderArgs& args) {
  return renderOptionOverrides(args.overrides, args.samples, args.resolution);
}

int runRender(const RenderArgs& args) {
  // A scene file per frame ('shot.####.json'), or one scene file for every frame.
  const bool scenePerFrame = hasFramePattern(args.scene);
  std::optional<SceneFile> shared;
  std::vector<int> frames;
  if (scenePerFrame) {
    if (!args.frame && args.frames.empty())
      throw InputError("the scene name '" + args.scene +
                       "' has a frame placeholder: give --frames or --frame");
    frames = framesToRender(args, OptionsDesc{});
    // Every frame's file before the first render: a missing frame 4 must not cost 3 renders.
    for (int frame : frames) {
      try {
        checkRenderSceneFile(expandFramePattern(args.scene, frame));
      } catch (const InputError& e) {
        rethrowForFrame(e, frame);
      }
    }
  } else {
    shared.emplace(loadScene(args.scene, args));
    frames = framesToRender(args, shared->options());
  }
  const bool sequence = frames.size() > 1;
  ShotRender shot(shotSettings(args), builtinRegistries());
  for (int frame : frames) {
    try {
      if (scenePerFrame)
        renderFrame(shot, args, loadScene(expandFramePattern(args.scene, frame), args), frame,
                    sequence, true);
      else
        renderFrame(shot, args, *shared, frame, sequence, false);
    } catch (const InputError& e) {
      if (!sequence) throw;
      rethrowForFrame(e, frame);
    } catch (const RuntimeError& e) {
      if (!sequence) throw;
      rethrowForFrame(e, frame);
    }
  }
  return 0;
}

CommandAction setupRenderCommand(CLI::App& sub) {
  auto args = std::make_shared<RenderArgs>();
  sub.add_option("scene", args->scene,
                 "Scene file (.json, comments allowed; or a glTF 2.0 .gltf/.glb); 'shot.####.json' "
                 "reads one per frame")
      ->required();
  sub.add_option("-o,--output", args->output,
                 "Output EXR (default: outputs.exr of the scene); for frames name it "
                 "shot.####.exr (or %04d, $F4)");
  sub.add_option("--preview", args->preview,
                 "Preview image (.png/.jpg/.tif; 'none' to skip; default: the EXR name with "
                 ".png); frames as in -o");
  addThreadsOption(sub, args->threads);
  sub.add_option("--region", args->region,
                 "Render only pixels X0 <= x < X1, Y0 <= y < Y1 (the EXR data window); "
                 "the pixels equal those of the full frame")
      ->transform(decimalInteger())
      ->type_size(4)  // one value of four numbers: help shows "X0 Y0 X1 Y1", not "x 4"
      ->expected(1)
      ->type_name("X0 Y0 X1 Y1");
  sub.add_option("--tile", args->tile,
                 "Render band I of N (0-based, rows I*H/N to (I+1)*H/N, full width) for "
                 "passforge merge; the EXR's data window is the band")
      ->type_name("I/N")
      ->excludes("--region");
  sub.add_option("--resolution", args->resolution, "Override options.width/height, e.g. 1280x720")
      ->type_name("WxH");
  sub.add_option("--samples", args->samples, "Override options.samples (camera samples per pixel)")
      ->transform(decimalInteger());
  sub.add_option("--set", args->overrides,
                 "Override any scene value before parsing, e.g. --set options.shadows=false "
                 "--set shaders.floor.params.exponent=40 (VALUE is JSON, else a string)")
      ->type_name("KEY=VALUE");
  sub.add_option("--frames", args->frames,
                 "Render frames START-END[xSTEP], e.g. 1001-1048 or 1001-1048x2 (default: "
                 "options.frames of the scene)")
      ->type_name("A-B[xS]");
  sub.add_option("--frame", args->frame, "Render only frame N of an animated scene")
      ->transform(decimalInteger())
      ->type_name("N");
  sub.add_flag("--skip-existing", args->skipExisting,
               "Leave frames alone whose EXR exists and reads back complete");
  sub.add_flag("-q,--quiet", args->quiet, "No progress bar and no statistics");
  sub.footer(
      "Renders a scene file (JSON, docs/scene-format.md) to a multilayer OpenEXR with the\n"
      "requested passes (docs/passes.md) and an 8-bit preview of beauty through the OCIO\n"
      "display/view (docs/color.md).\n\n"
      "Examples:\n"
      "  passforge render examples/cornell.json -o cornell.exr\n"
      "  passforge render model.glb --set options.samples=16\n"
      "  passforge render scene.json --resolution 1920x1080 --samples 16 --threads 8\n"
      "  passforge render scene.json --region 0 0 64 64 -o corner.exr\n"
      "  passforge render examples/turntable.json --frames 1001-1048 -o shot.####.exr\n"
      "  passforge render 'export/shot.####.json' --frames 1-10 --skip-existing\n"
      "Exit codes: 0 success, 1 runtime failure, 2 bad scene or arguments (outputs are checked\n"
      "before rendering); 130/143 interrupted by SIGINT/SIGTERM (docs/reliability.md).");
  return [args] { return runRender(*args); };
}

}  // namespace pf
