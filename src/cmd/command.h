// The subcommand seam: each file in src/cmd registers its options and returns
// the action main() runs when that subcommand was chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace pf {

// Returns the process exit code (see docs/cli.md).
using CommandAction = std::function<int()>;

// The exit codes of the failures that are not a command's own verdict. A command whose 1 or
// 2 means something else (diff: warnings, failure) declares its own.
struct ExitCodes {
  int runtimeFailure = 1;  // could not read or write, out of memory, a library's exception
  int usageError = 2;      // a usage error or bad input
  bool operator==(const ExitCodes&) const = default;
};

struct CommandEntry {
  const char* name;
  const char* description;  // its line in --help
  CommandAction (*setup)(CLI::App&);
  ExitCodes exitCodes = {};
};

// Every subcommand, in the order --help lists them (cmd/command_table.cpp).
std::span<const CommandEntry> commandTable();

// The transform of every whole-number option: an optional '-' and decimal digits that fit
// an int, handed on without leading zeros (->transform, since ->check would not hand the
// string on). CLI11 alone converts with strtoll's base 0, so "--frame 0x10" was frame 16
// and "--threads 010" was 8.
const CLI::Validator& decimalInteger();

// The worker threads to ask TBB for: `requested` (0: every core), capped to the cores this
// process may use. TBB itself caps larger arenas, printing its own warning even under -q;
// passforge says it once in its words instead, unless `quiet`.
int workerThreads(int requested, bool quiet);
// --threads N, 0..kMaxThreads (core/thread_count.h); 0, the default, is every core.
void addThreadsOption(CLI::App& sub, int& threads);

// Under --verbose: where EXR reads left the fast path for OpenImageIO, and why.
void printFastPathNotes(const std::vector<std::string>& notes);

CommandAction setupRenderCommand(CLI::App& sub);
CommandAction setupInfoCommand(CLI::App& sub);
CommandAction setupCompCommand(CLI::App& sub);
CommandAction setupSheetCommand(CLI::App& sub);
CommandAction setupDiffCommand(CLI::App& sub);
extern const ExitCodes kDiffExitCodes;  // 4 runtime failure, 5 usage error (docs/diff.md)
CommandAction setupBakeCommand(CLI::App& sub);
CommandAction setupShadersCommand(CLI::App& sub);
CommandAction setupLightsCommand(CLI::App& sub);
CommandAction setupPassesCommand(CLI::App& sub);
CommandAction setupOperationsCommand(CLI::App& sub);
CommandAction setupMergeCommand(CLI::App& sub);
CommandAction setupFarmCommand(CLI::App& sub);

}  // namespace pf
