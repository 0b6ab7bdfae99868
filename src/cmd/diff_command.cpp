// passforge diff REF.exr NEW.exr: pass-wise comparison with per-class thresholds.
#include <iostream>
#include <memory>

#include "cmd/command.h"
#include "diff/diff_command_run.h"
#include "diff/diff_result.h"

namespace pf {

// 1 and 2 are diff's verdicts (warnings, failure), so its other failures have codes of their
// own: a script never mistakes an unreadable file or a typo for a regression.
const ExitCodes kDiffExitCodes{.runtimeFailure = kDiffUnreadable, .usageError = kDiffUsage};

CommandAction setupDiffCommand(CLI::App& sub) {
  auto o = std::make_shared<DiffCommandOptions>();
  sub.add_option("reference", o->reference, "Reference OpenEXR (single- or multi-part)")
      ->required();
  sub.add_option("new", o->actual, "New OpenEXR to compare against the reference")->required();
  sub.add_option("--config", o->configPath,
                 "Thresholds JSON applied over the built-in defaults "
                 "(config/diff-thresholds.json documents them)");
  sub.add_option("--json", o->jsonPath, "Write the JSON report (schema passforge-diff/1)");
  sub.add_option("--html", o->htmlDir,
                 "Write an HTML report with thumbnails into this directory (index.html)");
  sub.add_option("--diff-exr", o->diffExrPath,
                 "Write new - reference per compared layer as a float EXR");
  sub.add_flag("--warn", o->warnIsError, "Exit 1 when there are warnings but no failure");
  sub.add_flag("--update", o->update,
               "Accept the new file: copy it over the reference when they differ (exit 0)");
  sub.add_flag("-q,--quiet", o->quiet, "No summary on stdout");
  sub.add_flag("-v,--verbose", o->verbose, "Print the reasons and notes of every layer");
  sub.add_option("--ocio", o->ocioConfig,
                 "OCIO config for the HTML thumbnails (default: $OCIO, else the bundled one)");
  sub.add_option("--display", o->display, "OCIO display for the HTML thumbnails");
  sub.add_option("--view", o->view, "OCIO view for the HTML thumbnails");
  sub.add_option("--thumbnail-size", o->thumbnailSize, "Longest side of the HTML thumbnails")
      ->transform(decimalInteger())
      ->check(CLI::Range(8, 4096));
  sub.footer(
      "Layers are matched by name whatever the part layout. Thresholds depend on the pass\n"
      "class (lighting noise-aware, ids exact, depth/P relative, N angular) and can be set\n"
      "per layer with --config. NaN or Inf against a number always fails.\n"
      "Exit codes: 0 pass, 1 warnings only (with --warn), 2 failure, 3 size or layout\n"
      "mismatch, 4 unreadable input, unwritable output or another runtime failure, 5 usage\n"
      "error or bad --config (nothing compared); 130/143 interrupted by SIGINT/SIGTERM.\n"
      "See docs/diff.md.");
  return [o] { return runDiffCommand(*o, std::cout, std::cerr); };
}

}  // namespace pf
