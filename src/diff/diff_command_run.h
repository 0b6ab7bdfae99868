// Everything `passforge diff` does after parsing its command line: compare, print, write
// the reports, update the reference, and return the exit code (docs/diff.md).
#pragma once

#include <ostream>
#include <string>

namespace pf {

struct DiffCommandOptions {
  std::string reference, actual;
  std::string configPath;                 // --config
  std::string jsonPath;                   // --json
  std::string htmlDir;                    // --html
  std::string diffExrPath;                // --diff-exr
  bool warnIsError = false;               // --warn
  bool update = false;                    // --update
  bool quiet = false;                     // --quiet: no summary on stdout
  bool verbose = false;                   // --verbose: reasons and notes of every layer
  std::string ocioConfig, display, view;  // thumbnails of lighting layers
  int thumbnailSize = 192;
  int stripRows = 0;  // 0 = automatic
};

// Returns 0 pass, 1 warnings (with warnIsError), 2 failure, 3 size/layout mismatch,
// 4 unreadable input or unwritable output. Bad thresholds configs throw InputError.
int runDiffCommand(const DiffCommandOptions& options, std::ostream& out, std::ostream& err);

}  // namespace pf
