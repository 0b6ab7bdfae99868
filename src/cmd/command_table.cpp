// Every subcommand: its name, its line in --help, its setup and its exit codes. Adding a
// subcommand is one row here plus its own file.
#include "cmd/command.h"

namespace pf {

std::span<const CommandEntry> commandTable() {
  static const CommandEntry kCommands[] = {
      {"render", "Render a scene to a multilayer OpenEXR and a preview image", setupRenderCommand},
      {"merge", "Merge the tiles of one frame (render --tile I/N) into the whole frame, bit-exact",
       setupMergeCommand},
      {"farm", "Render a shot on a Slurm cluster: submit, status, resume (docs/farm.md)",
       setupFarmCommand},
      {"bake", "Bake a shader (default: bent normals + occlusion) into an instance's uv texture",
       setupBakeCommand},
      {"info", "Describe an EXR file: parts, layers, channels, compression, metadata",
       setupInfoCommand},
      {"diff", "Compare two multilayer EXRs pass by pass with per-class thresholds",
       setupDiffCommand, kDiffExitCodes},
      {"comp", "Recombine the passes of a multilayer EXR with a recipe (gains, AO, over, ...)",
       setupCompCommand},
      {"sheet", "Contact sheet of every layer of an EXR, labeled with names and ranges",
       setupSheetCommand},
      {"shaders", "List the shader library: every shader's parameters, types and defaults",
       setupShadersCommand},
      {"lights", "List the light types: every type's keys, types, defaults and ranges",
       setupLightsCommand},
      {"passes", "List the passes (AOVs) passforge can write: names, classes, channels",
       setupPassesCommand},
      {"operations", "List the comp operations: every operation's keys and what it computes",
       setupOperationsCommand},
  };
  return kCommands;
}

}  // namespace pf
