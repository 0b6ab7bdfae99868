// The subcommand seam: each file in src/cmd registers its options and returns
// the action main() runs when that subcommand was chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace pf {

// Returns the process exit code (see docs/cli.md).
using CommandAction = std::function<int()>;

// The transform of every whole-number option: an optional '-' and decimal digits that fit
// an int, handed on without leading zeros (->transform, since ->check would not hand the
// string on). CLI11 alone converts with strtoll's base 0, so "--frame 0x10" was frame 16
// and "--threads 010" was 8.
const CLI::Validator& decimalInteger();

// The worker threads to ask TBB for: `requested` (0: every core), capped to the cores this
// process may use. TBB itself caps larger arenas, printing its own warning even under -q;
// passforge says it once in its words instead, unless `quiet`.
int workerThreads(int requested, bool quiet);

// Under --verbose: where EXR reads left the fast path for OpenImageIO, and why.
void printFastPathNotes(const std::vector<std::string>& notes);

CommandAction setupRenderCommand(CLI::App& sub);
CommandAction setupInfoCommand(CLI::App& sub);
CommandAction setupCompCommand(CLI::App& sub);
CommandAction setupSheetCommand(CLI::App& sub);
CommandAction setupDiffCommand(CLI::App& sub);
CommandAction setupBakeCommand(CLI::App& sub);
CommandAction setupShadersCommand(CLI::App& sub);
CommandAction setupLightsCommand(CLI::App& sub);
CommandAction setupPassesCommand(CLI::App& sub);
CommandAction setupOperationsCommand(CLI::App& sub);
CommandAction setupMergeCommand(CLI::App& sub);
CommandAction setupFarmCommand(CLI::App& sub);

}  // namespace pf
