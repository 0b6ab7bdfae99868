// passforge: multi-pass renderer, compositor and pass-wise diff.
#include <fmt/core.h>

#include <cstdio>
#include <exception>
#include <vector>

#include "cmd/command.h"
#include "core/error.h"

namespace {

struct CommandEntry {
  const char* name;
  const char* description;
  pf::CommandAction (*setup)(CLI::App&);
};

// Adding a subcommand is one line here plus its own file.
const CommandEntry kCommands[] = {
    {"render", "Render a scene to a multilayer OpenEXR and a preview image",
     pf::setupRenderCommand},
    {"bake", "Bake a shader (default: bent normals + occlusion) into an instance's uv texture",
     pf::setupBakeCommand},
    {"info", "Describe an EXR file: parts, layers, channels, compression, metadata",
     pf::setupInfoCommand},
    {"diff", "Compare two multilayer EXRs pass by pass with per-class thresholds",
     pf::setupDiffCommand},
    {"comp", "Recombine the passes of a multilayer EXR with a recipe (gains, AO, over, ...)",
     pf::setupCompCommand},
    {"sheet", "Contact sheet of every layer of an EXR, labeled with names and ranges",
     pf::setupSheetCommand},
    {"shaders", "List the shader library: every shader's parameters, types and defaults",
     pf::setupShadersCommand},
    {"lights", "List the light types: every type's keys, types, defaults and ranges",
     pf::setupLightsCommand},
    {"passes", "List the passes (AOVs) passforge can write: names, classes, channels",
     pf::setupPassesCommand},
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"passforge " PASSFORGE_VERSION
               " - multi-pass renderer (mental ray base shaders on Embree), compositor and "
               "pass-wise diff for multilayer OpenEXR"};
  app.set_version_flag("--version", "passforge " PASSFORGE_VERSION);
  app.require_subcommand(1);
  // Usage errors read like every other error (subcommands copy this when added).
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "passforge: error: " + std::string(e.what()) +
           "\nRun with --help for more information.\n";
  });
  app.footer(
      "Run 'passforge <command> --help' for a command's options.\n"
      "Exit codes: 0 success, 1 runtime failure, 2 bad input (usage, scene, recipe);\n"
      "'diff' documents its own codes.");

  std::vector<std::pair<CLI::App*, pf::CommandAction>> commands;
  for (const CommandEntry& entry : kCommands) {
    CLI::App* sub = app.add_subcommand(entry.name, entry.description);
    commands.emplace_back(sub, entry.setup(*sub));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    for (auto& [sub, action] : commands)
      if (sub->parsed()) return action();
  } catch (const pf::InputError& e) {
    fmt::print(stderr, "passforge: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "passforge: error: {}\n", e.what());
    return 1;
  }
  return 2;
}
