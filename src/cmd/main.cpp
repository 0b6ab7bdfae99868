// passforge: multi-pass renderer, compositor and pass-wise diff.
#include <fmt/core.h>
#include <fmt/format.h>

#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "cmd/command.h"
#include "core/error.h"
#include "core/interrupt_cleanup.h"
#include "core/json_source.h"
#include "core/limits.h"
#include "core/printable_text.h"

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
    {"merge", "Merge the tiles of one frame (render --tile I/N) into the whole frame, bit-exact",
     pf::setupMergeCommand},
    {"farm", "Render a shot on a Slurm cluster: submit, status, resume (docs/farm.md)",
     pf::setupFarmCommand},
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
    {"operations", "List the comp operations: every operation's keys and what it computes",
     pf::setupOperationsCommand},
};

// Exit codes of failures that are not bad input: 1, but 4 for diff, whose 1 means "warnings"
// and whose 4 means it could not read or write (docs/diff.md).
int runtimeFailureCode(const std::string& command) {
  return command == "diff" ? 4 : 1;
}

// Exit codes of usage errors and bad input: 2, but 5 for diff, whose 2 means "failed".
int usageErrorCode(const std::string& command) {
  return command == "diff" ? 5 : 2;
}

// The command named on the command line (for the exit code of a line CLI11 refused): the
// first word that is not an option or the value of --limit.
std::string commandOf(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--limit") {
      ++i;
    } else if (!arg.empty() && arg[0] != '-') {
      return arg;
    }
  }
  return "";
}

// An unknown first word, which CLI11 reports as "A subcommand is required": name it, with
// the nearest command when one is close. "" when the word is a command (or there is none).
std::string unknownCommandMessage(const std::string& word) {
  if (word.empty()) return "";
  std::vector<std::string> names;
  for (const CommandEntry& entry : kCommands) {
    if (word == entry.name) return "";
    names.push_back(entry.name);
  }
  const std::string nearest = pf::closestMatch(word, names);
  return fmt::format("unknown command '{}'{} (commands: {}; passforge --help describes them)", word,
                     nearest.empty() ? "" : "; did you mean '" + nearest + "'?",
                     fmt::join(names, ", "));
}

}  // namespace

int main(int argc, char** argv) {
  // First: a Ctrl-C or SIGTERM from here on removes the temporary files of outputs being
  // written and exits 130 or 143.
  pf::installInterruptCleanup();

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
      "Exit codes: 0 success, 1 runtime failure (also out of memory), 2 bad input (usage,\n"
      "scene, recipe, output path); 130 interrupted (SIGINT), 143 terminated (SIGTERM), with\n"
      "temporary files removed and the destination untouched. 'diff' documents its own codes.");

  // Raisable limits, for every command (before or after its name): core/limits.h.
  std::vector<std::string> limits;
  std::string limitHelp =
      "Raise (or lower) a resource limit for this run, e.g. "
      "image_memory=64; repeatable. Limits:";
  for (const pf::LimitDef& def : pf::limitTable())
    limitHelp +=
        fmt::format("\n  {} ({}, default {}): {}", def.name, def.unit, def.defaultValue, def.doc);
  app.add_option("--limit", limits, limitHelp)->type_name("NAME=VALUE");
  app.fallthrough();

  std::vector<std::pair<CLI::App*, pf::CommandAction>> commands;
  for (const CommandEntry& entry : kCommands) {
    CLI::App* sub = app.add_subcommand(entry.name, entry.description);
    commands.emplace_back(sub, entry.setup(*sub));
  }

  if (const std::string unknown = unknownCommandMessage(commandOf(argc, argv)); !unknown.empty()) {
    fmt::print(stderr, "passforge: error: {}\n", unknown);
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : usageErrorCode(commandOf(argc, argv));
  }

  std::string command = commandOf(argc, argv);
  try {
    for (const std::string& limit : limits) pf::applyLimitOption(limit);
    for (auto& [sub, action] : commands)
      if (sub->parsed()) {
        command = sub->get_name();
        return action();
      }
  } catch (const pf::InputError& e) {
    // Messages quote names from files: a layer name must not drive the terminal.
    fmt::print(stderr, "passforge: error: {}\n", pf::printableLines(e.what()));
    return usageErrorCode(command);
  } catch (const std::bad_alloc&) {
    fmt::print(stderr,
               "passforge: error: out of memory while running '{}': an allocation failed "
               "(std::bad_alloc), the input needs more memory than this process may use; no "
               "output was left half-written (limits: docs/reliability.md)\n",
               command);
    return runtimeFailureCode(command);
  } catch (const pf::RuntimeError& e) {
    fmt::print(stderr, "passforge: error: {}\n", pf::printableLines(e.what()));
    return runtimeFailureCode(command);
  } catch (const std::exception& e) {
    // A library's exception that no room translated: say so rather than show it bare.
    fmt::print(stderr, "passforge: error: while running '{}': {}\n", command,
               pf::printableLines(e.what()));
    return runtimeFailureCode(command);
  }
  return 2;
}
