// passforge render: scene file -> multilayer EXR + color-managed preview.
#include <fmt/core.h>

#include <charconv>
#include <chrono>
#include <filesystem>
#include <optional>
#include <string_view>

#include "cmd/command.h"
#include "core/error.h"
#include "core/input_file.h"
#include "io/exr_writer.h"
#include "io/preview_writer.h"
#include "render/render_job.h"
#include "render/render_outputs.h"
#include "render/scene_builder.h"
#include "scene/scene_parser.h"

namespace pf {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct RenderArgs {
  std::string scene;
  std::string output;
  std::string preview;
  int threads = 0;
  std::vector<int> region;
  std::string resolution;
  int samples = 0;
  std::vector<std::string> overrides;
  bool quiet = false;
};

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

// --resolution becomes options.width/height overrides, so the scene's own limits (the
// pixel count) judge it exactly as they judge the scene file.
std::vector<std::string> overridesWithResolution(const RenderArgs& args) {
  std::vector<std::string> overrides = args.overrides;
  if (!args.resolution.empty()) {
    int width = 0, height = 0;
    parseResolution(args.resolution, width, height);
    overrides.push_back(fmt::format("options.width={}", width));
    overrides.push_back(fmt::format("options.height={}", height));
  }
  return overrides;
}

void applyCommandLine(const RenderArgs& args, SceneDesc& desc) {
  if (args.samples != 0) {
    if (args.samples < 0 || args.samples > 65536)
      throw InputError(fmt::format("--samples {} is not in 1..65536", args.samples));
    desc.options.samples = args.samples;
  }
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

int runRender(const RenderArgs& args) {
  checkInputFile(args.scene, "scene file", kMaxSceneFileBytes);  // not /dev/zero, not 40 GB
  auto t0 = Clock::now();
  auto seconds = [](Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
  };

  SceneDesc desc =
      loadSceneFile(args.scene, overridesWithResolution(args), builtinShaders(), builtinLights());
  applyCommandLine(args, desc);
  ExrWriteOptions exrOptions{desc.outputs.compression, desc.outputs.multipart};
  validateExrWriteOptions(exrOptions);
  // Before building and rendering: a bad output name must cost neither, nor touch old files.
  const RenderOutputs outputs = checkRenderOutputs(desc.outputs, lightGroupNames(desc));
  createParentDirectory(outputs.exr);
  if (!outputs.preview.empty()) createParentDirectory(outputs.preview);
  double parseSeconds = seconds(t0);

  auto t1 = Clock::now();
  BuiltScene built = buildScene(desc, builtinShaders());
  double buildSeconds = seconds(t1);

  RenderJobOptions options;
  options.threads = args.threads;
  options.progress = !args.quiet;
  if (!args.region.empty())
    options.region = Region{args.region[0], args.region[1], args.region[2], args.region[3]};
  RenderJobResult result = renderBuiltScene(desc, built, options);
  for (const std::string& w : result.warnings) fmt::print(stderr, "passforge: warning: {}\n", w);

  auto t2 = Clock::now();
  writeExr(outputs.exr, result.image, exrOptions);
  const std::string& preview = outputs.preview;
  if (!preview.empty())
    writePreview(preview, result.image, *built.color, desc.options.color.display,
                 desc.options.color.view);

  RenderStats& stats = result.stats;
  stats.phases.insert(stats.phases.begin(), {{"parse", parseSeconds}, {"build", buildSeconds}});
  stats.phases.push_back({"write", seconds(t2)});
  if (!args.quiet) {
    fmt::print("{}", stats.format());
    fmt::print("wrote {}{}\n", outputs.exr, preview.empty() ? "" : " and " + preview);
  }
  return 0;
}

}  // namespace

CommandAction setupRenderCommand(CLI::App& sub) {
  auto args = std::make_shared<RenderArgs>();
  sub.add_option("scene", args->scene, "Scene file (.json; comments allowed)")
      ->required()
      ->check(CLI::ExistingFile);
  sub.add_option("-o,--output", args->output, "Output EXR (default: outputs.exr of the scene)");
  sub.add_option("--preview", args->preview,
                 "Preview image (.png/.jpg/.tif; 'none' to skip; default: the EXR name with .png)");
  sub.add_option("--threads", args->threads, "Worker threads (default: all cores)")
      ->check(CLI::Range(0, 1024));
  sub.add_option("--region", args->region,
                 "Render only pixels X0 <= x < X1, Y0 <= y < Y1 (the EXR data window); "
                 "the pixels equal those of the full frame")
      ->expected(4)
      ->type_name("X0 Y0 X1 Y1");
  sub.add_option("--resolution", args->resolution, "Override options.width/height, e.g. 1280x720")
      ->type_name("WxH");
  sub.add_option("--samples", args->samples, "Override options.samples (camera samples per pixel)");
  sub.add_option("--set", args->overrides,
                 "Override any scene value before parsing, e.g. --set options.shadows=false "
                 "--set shaders.floor.params.exponent=40 (VALUE is JSON, else a string)")
      ->type_name("KEY=VALUE");
  sub.add_flag("-q,--quiet", args->quiet, "No progress bar and no statistics");
  sub.footer(
      "Renders a scene file (JSON, docs/scene-format.md) to a multilayer OpenEXR with the\n"
      "requested passes (docs/passes.md) and an 8-bit preview of beauty through the OCIO\n"
      "display/view (docs/color.md).\n\n"
      "Examples:\n"
      "  passforge render examples/cornell.json -o cornell.exr\n"
      "  passforge render scene.json --resolution 1920x1080 --samples 16 --threads 8\n"
      "  passforge render scene.json --region 0 0 64 64 -o corner.exr\n"
      "Exit codes: 0 success, 1 runtime failure, 2 bad scene or arguments (outputs are checked\n"
      "before rendering); 130/143 interrupted by SIGINT/SIGTERM (docs/reliability.md).");
  return [args] { return runRender(*args); };
}

}  // namespace pf
