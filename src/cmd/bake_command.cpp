// passforge bake: one instance's uv space through a shader node into a texture.
#include <fmt/core.h>

#include <chrono>

#include "cmd/command.h"
#include "core/atomic_output.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/thread_count.h"
#include "io/exr_writer.h"
#include "render/scene_builder.h"
#include "render/uv_baker.h"
#include "scene/scene_parser.h"
#include "shaders/registry.h"

namespace pf {
namespace {

struct BakeArgs {
  std::string scene;
  std::string instance;
  std::string output;
  std::string shader;
  int resolution = 512;
  int dilation = 4;
  int samples = 64;
  int threads = 0;
  bool half = false;
  std::vector<std::string> overrides;
  bool quiet = false;
};

int instanceIndex(const SceneDesc& desc, const std::string& name) {
  for (size_t i = 0; i < desc.instances.size(); ++i)
    if (desc.instances[i].name == name) return static_cast<int>(i);
  std::string known;
  for (const InstanceDesc& i : desc.instances) known += (known.empty() ? "" : ", ") + i.name;
  throw InputError(fmt::format("{}: no instance '{}' to bake (instances: {})", desc.file, name,
                               known.empty() ? "none" : known));
}

int runBake(const BakeArgs& args) {
  checkInputFile(args.scene, "scene file", Limit::SceneFile);
  checkExrOutputPath(args.output, "the bake output (-o)");  // before any baking
  createOutputFolder(args.output);
  const auto start = std::chrono::steady_clock::now();
  SceneDesc desc = loadSceneFile(args.scene, args.overrides, builtinShaders(), builtinLights());
  const int instance = instanceIndex(desc, args.instance);
  std::string node = args.shader;
  if (node.empty()) {
    if (args.samples < 1 || args.samples > 65536)
      throw InputError(fmt::format("--samples {} is not in 1..65536", args.samples));
    node = addDefaultBakeShader(desc, args.samples);
  }
  BuiltScene built = buildScene(desc, builtinShaders());
  const Shader* shader = built.scene->shaderNamed(node);
  if (!shader)
    throw InputError(
        fmt::format("{}: --shader '{}' is not a shader node of the scene", desc.file, node));

  BakeSettings settings;
  settings.resolution = args.resolution;
  settings.dilation = args.dilation;
  settings.threads = workerThreads(args.threads, args.quiet);
  settings.pixelType = args.half ? PixelType::Half : PixelType::Float;
  settings.progress = !args.quiet;
  BakeResult result = bakeInstance(*built.scene, instance, *shader, settings);
  writeExr(args.output, result.image, ExrWriteOptions{"zip", false});

  if (result.overlapTexels > 0)
    fmt::print(stderr,
               "passforge: warning: {} texels lie in more than one uv triangle of '{}': its uvs "
               "overlap and those texels hold one of the surfaces\n",
               result.overlapTexels, args.instance);
  if (!args.quiet) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    uint64_t rays = 0;
    for (uint64_t r : result.rays) rays += r;
    fmt::print(
        "baked '{}' with '{}': {}x{} texels, {} on the surface, {} dilated, {} rays "
        "({} occlusion), {:.2f} s\n",
        args.instance, node, args.resolution, args.resolution, result.coveredTexels,
        result.dilatedTexels, rays, result.rays[static_cast<size_t>(RayKind::Occlusion)], seconds);
    fmt::print("wrote {}\n", args.output);
  }
  return 0;
}

}  // namespace

CommandAction setupBakeCommand(CLI::App& sub) {
  auto args = std::make_shared<BakeArgs>();
  sub.add_option("scene", args->scene, "Scene file (.json)")->required()->check(CLI::ExistingFile);
  sub.add_option("--instance", args->instance, "The instance whose uv space is baked")->required();
  sub.add_option("-o,--output", args->output, "Output EXR (RGBA, raw data)")->required();
  sub.add_option("--resolution", args->resolution, "Texels per side (default 512)")
      ->transform(decimalInteger())
      ->check(CLI::Range(1, 16384));
  sub.add_option("--shader", args->shader,
                 "Shader node of the scene to bake (default: a mib_amb_occlusion with "
                 "output_mode 2 and occlusion_in_alpha: bent normals, occlusion in alpha)");
  sub.add_option("--samples", args->samples,
                 "Probe rays of the default bake shader (default 64; ignored with --shader)")
      ->transform(decimalInteger());
  sub.add_option("--dilate", args->dilation,
                 "Rings of empty texels filled across uv seams (default 4)")
      ->transform(decimalInteger())
      ->check(CLI::Range(0, kMaxThreads));
  addThreadsOption(sub, args->threads);
  sub.add_flag("--half", args->half,
               "Write half floats (half the size; bent normals and "
               "occlusion keep 3 decimal digits)");
  sub.add_option("--set", args->overrides, "Override a scene value, as for render")
      ->type_name("KEY=VALUE");
  sub.add_flag("-q,--quiet", args->quiet, "No summary");
  sub.footer(
      "Evaluates a shader over the instance's uv layout into a texture (like mental ray's\n"
      "lightmap writing): each texel the instance's uv triangles touch is shaded at its\n"
      "surface point, then empty texels next to them are filled (dilation) so filtered\n"
      "lookups across uv seams stay valid. Read the result with a texture_lookup node\n"
      "(\"data\": true) feeding mib_bent_normal_env (docs/baking.md).\n\n"
      "Example:\n"
      "  passforge bake examples/bake-bent-normals.json --instance floor -o floor-bent.exr\n"
      "Exit codes: 0 success, 1 runtime failure, 2 bad scene or arguments (also an -o not\n"
      "ending in .exr, checked before baking); 130/143 interrupted by SIGINT/SIGTERM.");
  return [args] { return runBake(*args); };
}

}  // namespace pf
