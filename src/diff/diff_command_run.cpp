// `passforge diff` after its command line: compare, print, write reports.
#include "diff/diff_command_run.h"

#include <fmt/core.h>

#include <filesystem>

#include "core/atomic_output.h"
#include "core/error.h"
#include "core/printable_text.h"
#include "diff/diff_engine.h"
#include "diff/html_report.h"
#include "diff/json_report.h"
#include "diff/reference_update.h"
#include "diff/text_report.h"
#include "diff/thresholds.h"
#include "io/color_manager.h"
#include "io/exr_writer.h"

namespace pf {

namespace {

void writeOutputs(const DiffCommandOptions& o, const DiffOutputs& d) {
  if (!o.jsonPath.empty()) writeDiffJson(o.jsonPath, d.result, o.warnIsError);
  if (!o.diffExrPath.empty() && d.difference)
    writeExr(o.diffExrPath, *d.difference, ExrWriteOptions{"zip", false});
  if (!o.htmlDir.empty()) {
    std::unique_ptr<ColorManager> cm =
        ColorManager::load(ColorSettings::forDisplay(o.ocioConfig, o.display, o.view));
    HtmlReportInputs in;
    in.result = &d.result;
    in.warnIsError = o.warnIsError;
    in.geometry = d.thumbnailGeometry;
    in.thumbnails = &d.thumbnails;
    std::shared_ptr<const ColorConversion> view = cm->displayView(o.display, o.view);
    in.displayView = view.get();
    in.viewDescription = fmt::format("the OCIO view ({}display {}, view {})",
                                     o.ocioConfig.empty() ? "" : "config " + o.ocioConfig + ", ",
                                     o.display.empty() ? "default" : "'" + o.display + "'",
                                     o.view.empty() ? "default" : "'" + o.view + "'");
    writeDiffHtml(o.htmlDir, in);
  }
}

// A report written over an input would destroy the render it describes (`--diff-exr
// REF.exr` replaced the reference with the difference image). Nothing asks for that.
void checkOutputIsNoInput(const DiffCommandOptions& o, const std::string& output,
                          const char* option) {
  std::error_code ec;
  if (!std::filesystem::exists(output, ec)) return;
  for (const auto& [input, role] :
       {std::pair{o.reference, "reference"}, std::pair{o.actual, "new render"}})
    if (std::filesystem::equivalent(output, input, ec))
      throw InputError(
          fmt::format("{} '{}' is the {} '{}': diff would replace a file it "
                      "compares (choose another {} path)",
                      option, output, role, input, option));
}

// Before comparing: outputs that cannot be written as asked are usage errors (diff's exit 5),
// their folders included (`--json /proc/nope/r.json` used to compare, then exit 4).
void checkOutputPaths(const DiffCommandOptions& o) {
  if (!o.jsonPath.empty()) {
    checkOutputPath(o.jsonPath);
    checkOutputIsNoInput(o, o.jsonPath, "--json");
  }
  if (!o.diffExrPath.empty()) {
    checkExrOutputPath(o.diffExrPath, "--diff-exr");
    checkOutputIsNoInput(o, o.diffExrPath, "--diff-exr");
  }
  const std::string htmlIndex =
      o.htmlDir.empty() ? std::string() : (std::filesystem::path(o.htmlDir) / "index.html").string();
  if (!o.htmlDir.empty()) {
    std::error_code ec;
    if (std::filesystem::exists(o.htmlDir, ec) && !std::filesystem::is_directory(o.htmlDir, ec))
      throw InputError(fmt::format("--html '{}' is not a directory", o.htmlDir));
    checkOutputPath(htmlIndex);
    checkOutputIsNoInput(o, htmlIndex, "--html");
  }
  if (o.update) checkOutputPath(o.reference);
  // Only once every check passed, so a refused run makes no folder.
  for (const std::string& path : {o.jsonPath, o.diffExrPath, htmlIndex})
    if (!path.empty()) createOutputFolder(path);
}

}  // namespace

int runDiffCommand(const DiffCommandOptions& o, std::ostream& out, std::ostream& err) {
  const DiffThresholds thresholds = loadDiffThresholds(o.configPath);
  checkOutputPaths(o);

  std::error_code ec;
  const bool referenceExists = std::filesystem::exists(o.reference, ec);
  if (o.update && !referenceExists) {
    // A new scene: its first render becomes the reference, once it reads back whole.
    try {
      checkWholeExr(o.actual);
      copyOverReference(o.actual, o.reference);
    } catch (const RuntimeError& e) {
      err << "passforge diff: error: " << printableLines(e.what()) << "\n";
      return kDiffUnreadable;
    }
    if (!o.quiet)
      out << printableLines(fmt::format("created reference {} from {}\n", o.reference, o.actual));
    return kDiffPass;
  }

  DiffOptions options;
  options.referencePath = o.reference;
  options.newPath = o.actual;
  options.thresholdsSource = o.configPath.empty() ? "built-in" : o.configPath;
  options.thumbnails = !o.htmlDir.empty();
  options.thumbnailSize = o.thumbnailSize;
  options.differenceImage = !o.diffExrPath.empty();
  options.stripRows = o.stripRows;
  options.progress = !o.quiet;
  const DiffOutputs d = runDiff(options, thresholds);
  const DiffResult& r = d.result;

  // Names and header strings come from the files: escaped, so they cannot drive the terminal.
  if (!o.quiet) out << printableLines(diffTextReport(r, o.warnIsError, o.verbose));
  if (!r.readable) err << "passforge diff: error: " << printableLines(r.error) << "\n";

  try {
    writeOutputs(o, d);
  } catch (const RuntimeError& e) {
    err << "passforge diff: error: " << printableLines(e.what()) << "\n";
    return kDiffUnreadable;
  }

  if (o.update) {
    if (!r.readable) return kDiffUnreadable;
    if (!referenceNeedsUpdate(r, referenceExists)) {
      if (!o.quiet) out << printableLines(fmt::format("reference {} is up to date\n", o.reference));
      return kDiffPass;
    }
    try {
      copyOverReference(o.actual, o.reference);
    } catch (const RuntimeError& e) {
      err << "passforge diff: error: " << printableLines(e.what()) << "\n";
      return kDiffUnreadable;
    }
    if (!o.quiet)
      out << printableLines(fmt::format("updated reference {} from {}\n", o.reference, o.actual));
    return kDiffPass;
  }
  return diffExitCode(r, o.warnIsError);
}

}  // namespace pf
