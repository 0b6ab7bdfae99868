// passforge render: scene file -> multilayer EXR + color-managed preview.
#include <fmt/core.h>
#include <fmt/format.h>

#include <charconv>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string_view>

#include "cmd/command.h"
#include "cmd/render_run.h"
#include "core/error.h"
#include "core/frame_pattern.h"
#include "core/input_file.h"
#include "io/exr_complete.h"
#include "io/exr_writer.h"
#include "io/preview_writer.h"
#include "render/pass_layout.h"
#include "render/render_job.h"
#include "render/render_outputs.h"
#include "render/scene_builder.h"
#include "render/tile_merge.h"
#include "scene/frame_motion.h"
#include "scene/gltf_file.h"
#include "scene/scene_file.h"

namespace pf {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// "WIDTHxHEIGHT", both whole numbers from 1 to 65536 and nothing else.
void parseResolution(const std::string& text, int& width, int& height) {
  const size_t x = text.find_first_of("xX");
  auto whole = [](std::string_view digits, int& out) {
    const char* end = digits.data() + digits.size();
    auto [stop, ec] = std::from_chars(digits.data(), end, out);
    return !digits.empty() && digits.front() != '-' && ec == std::errc() && stop == end &&
           out >= 1 && out <= 65536;
  };
  if (x == std::string::npos || !whole(std::string_view(text).substr(0, x), width) ||
      !whole(std::string_view(text).substr(x + 1), height))
    throw InputError("--resolution '" + text + "' is not WIDTHxHEIGHT with sizes from 1 to 65536");
}

void applyCommandLine(const RenderArgs& args, SceneDesc& desc) {
  if (!args.output.empty()) desc.outputs.exr = args.output;
  if (!args.preview.empty()) desc.outputs.preview = args.preview;
}

// Output folders are created like a render farm's would be, before rendering; a path
// that cannot be a folder (e.g. under a file) is a runtime failure naming it.
void createParentDirectory(const std::string& file) {
  fs::path parent = fs::path(file).parent_path();
  if (parent.empty()) return;
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec)
    throw RuntimeError("cannot create the output folder '" + parent.string() +
                       "': " + ec.message());
}

// The frames to render: --frame, --frames, else options.frames of the scene.
std::vector<int> framesToRender(const RenderArgs& args, const OptionsDesc& options) {
  if (args.frame && !args.frames.empty()) throw InputError("give --frame or --frames, not both");
  if (args.frame) return {*args.frame};
  if (!args.frames.empty()) return parseFrameRange(args.frames, "--frames");
  const FrameRangeDesc& f = options.frames;
  if (!f.endGiven) return {f.start};
  return parseFrameRange(fmt::format("{}-{}x{}", f.start, f.end, f.step), "options.frames");
}

// One frame's files: the names with the frame put in. Several frames need a placeholder
// in each name, or each would overwrite the last.
RenderOutputs frameOutputs(const OutputDesc& outputs, const std::vector<std::string>& lightGroups,
                           int frame, bool sequence) {
  OutputDesc named = outputs;
  if (sequence && !hasFramePattern(outputs.exr))
    throw InputError("rendering several frames to one file '" + outputs.exr +
                     "': put the frame in the name, e.g. -o shot.####.exr (also %04d or $F4)");
  named.exr = expandFramePattern(outputs.exr, frame);
  if (!outputs.preview.empty() && outputs.preview != "none") {
    if (sequence && !hasFramePattern(outputs.preview))
      throw InputError("rendering several frames to one preview '" + outputs.preview +
                       "': put the frame in the name, e.g. --preview shot.####.png");
    named.preview = expandFramePattern(outputs.preview, frame);
  }
  return checkRenderOutputs(named, lightGroups);
}

// Whether a pass of the scene's outputs needs the scene a frame away (motion vectors).
bool writesMotion(const SceneDesc& desc) {
  PassLayoutRequest request{desc.outputs.passes, desc.outputs.pixelTypes, lightGroupNames(desc)};
  return PassLayout::resolve(request).needsMotion();
}

// The render of a sequence: one scene file, built once; each frame changes what moves.
class ShotRender {
 public:
  explicit ShotRender(const RenderArgs& args) : args_(args), builder_(builtinShaders()) {}

  // Renders `frame` of `file` (the same file for every frame, unless `fresh`: a scene file
  // per frame, built from scratch).
  void frame(const SceneFile& file, int frame, bool sequence, bool fresh) {
    auto t0 = Clock::now();
    SceneDesc desc = file.at(frame);
    applyCommandLine(args_, desc);
    ExrWriteOptions exrOptions{desc.outputs.compression, desc.outputs.multipart};
    validateExrWriteOptions(exrOptions);
    // Before building and rendering: a bad output name must cost neither, nor touch old files.
    const RenderOutputs outputs =
        frameOutputs(desc.outputs, lightGroupNames(desc), frame, sequence);
    if (args_.skipExisting && exrReadsBackComplete(outputs.exr)) {
      if (!args_.quiet) fmt::print("frame {}: {} is complete, skipped\n", frame, outputs.exr);
      return;
    }
    createParentDirectory(outputs.exr);
    if (!outputs.preview.empty()) createParentDirectory(outputs.preview);
    const FrameMotion motion = frameMotion(file, desc, writesMotion(desc));
    double parseSeconds = seconds(t0);

    auto t1 = Clock::now();
    if (!built_ || fresh) {
      built_ = builder_.build(desc, motion);
    } else {
      const SceneAnimation& a = file.animation();
      builder_.update(*built_, desc, motion,
                      a.animatesUnder("/shaders") || a.animatesUnder("/lights") ||
                          a.animatesUnder("/environment"));
    }
    double buildSeconds = seconds(t1);

    RenderJobOptions options;
    options.threads = args_.threads;
    options.progress = !args_.quiet;
    // A shot keeps one channel layout on every frame (Nuke reads a sequence's layers from
    // its first frame); a still leaves out black passes it did not name.
    options.dropBlackPasses = !sequence && !desc.options.frames.endGiven;
    if (!args_.region.empty())
      options.region = Region{args_.region[0], args_.region[1], args_.region[2], args_.region[3]};
    std::string tile;
    if (!args_.tile.empty()) {
      int index = 0, count = 0;
      parseTileSpec(args_.tile, index, count);
      const Box2i band = tileBand(index, count, desc.options.width, desc.options.height);
      options.region = Region{band.minX, band.minY, band.maxX, band.maxY};
      tile = fmt::format("{}/{}", index, count);
    }
    RenderJobResult result = renderBuiltScene(desc, *built_, options);
    // What passforge merge checks the tiles of a frame by (with the scene hash and frame).
    if (!tile.empty()) result.image.metadata.strings["passforge/tile"] = tile;
    for (const std::string& w : result.warnings)
      fmt::print(stderr, "passforge: warning: {}{}\n",
                 sequence ? fmt::format("frame {}: ", frame) : "", w);

    auto t2 = Clock::now();
    writeExr(outputs.exr, result.image, exrOptions);
    if (!outputs.preview.empty())
      writePreview(outputs.preview, result.image, *built_->color, desc.options.color.display,
                   desc.options.color.view);

    RenderStats& stats = result.stats;
    stats.phases.insert(stats.phases.begin(), {{"parse", parseSeconds}, {"build", buildSeconds}});
    stats.phases.push_back({"write", seconds(t2)});
    if (!args_.quiet) {
      if (sequence) fmt::print("frame {}\n", frame);
      fmt::print("{}", stats.format());
      if (!result.droppedBlackPasses.empty())
        fmt::print(
            "left out black passes (nothing reached them; name one in outputs.passes to "
            "keep it): {}\n",
            fmt::join(result.droppedBlackPasses, ", "));
      fmt::print("wrote {}{}\n", outputs.exr,
                 outputs.preview.empty() ? "" : " and " + outputs.preview);
    }
  }

 private:
  static double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
  }

  const RenderArgs& args_;
  ShotBuilder builder_;
  std::optional<BuiltScene> built_;
};

SceneFile loadScene(const std::string& path, const RenderArgs& args) {
  // Not /dev/zero, not 40 GB; a glTF scene carries its geometry, so it has the mesh limit.
  checkInputFile(path, "scene file", isGltfPath(path) ? Limit::ObjFile : Limit::SceneFile);
  return SceneFile::load(path, renderOverrides(args), builtinShaders(), builtinLights());
}

// The error of one frame of several, naming it.
template <typename Error>
[[noreturn]] void rethrowForFrame(const Error& e, int frame) {
  throw Error(fmt::format("frame {}: {}", frame, e.what()));
}

}  // namespace

// --resolution becomes options.width/height overrides, so the scene's own limits (the
// pixel count) judge it exactly as they judge the scene file.
std::vector<std::string> renderOverrides(const RenderArgs& args) {
  std::vector<std::string> overrides = args.overrides;
  // As an override, --samples is part of the evaluated scene and so of its hash: tiles
  // rendered with other samples do not merge.
  if (args.samples != 0) {
    if (args.samples < 0 || args.samples > 65536)
      throw InputError(fmt::format("--samples {} is not in 1..65536", args.samples));
    overrides.push_back(fmt::format("options.samples={}", args.samples));
  }
  if (!args.resolution.empty()) {
    int width = 0, height = 0;
    parseResolution(args.resolution, width, height);
    overrides.push_back(fmt::format("options.width={}", width));
    overrides.push_back(fmt::format("options.height={}", height));
  }
  return overrides;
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
  } else {
    shared.emplace(loadScene(args.scene, args));
    frames = framesToRender(args, shared->options());
  }
  const bool sequence = frames.size() > 1;
  ShotRender shot(args);
  for (int frame : frames) {
    try {
      if (scenePerFrame)
        shot.frame(loadScene(expandFramePattern(args.scene, frame), args), frame, sequence, true);
      else
        shot.frame(*shared, frame, sequence, false);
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
  sub.add_option("--threads", args->threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  sub.add_option("--region", args->region,
                 "Render only pixels X0 <= x < X1, Y0 <= y < Y1 (the EXR data window); "
                 "the pixels equal those of the full frame")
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
  sub.add_option("--samples", args->samples, "Override options.samples (camera samples per pixel)");
  sub.add_option("--set", args->overrides,
                 "Override any scene value before parsing, e.g. --set options.shadows=false "
                 "--set shaders.floor.params.exponent=40 (VALUE is JSON, else a string)")
      ->type_name("KEY=VALUE");
  sub.add_option("--frames", args->frames,
                 "Render frames START-END[xSTEP], e.g. 1001-1048 or 1001-1048x2 (default: "
                 "options.frames of the scene)")
      ->type_name("A-B[xS]");
  sub.add_option("--frame", args->frame, "Render only frame N of an animated scene")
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
