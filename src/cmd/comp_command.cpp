// passforge comp IN.exr -o OUT: recombine passes with a recipe (docs/compositing.md).
#include <fmt/core.h>
#include <fmt/format.h>

#include <memory>

#include "cmd/command.h"
#include "comp/comp_runner.h"
#include "core/atomic_output.h"
#include "core/printable_text.h"
#include "core/thread_count.h"

namespace pf {

CommandAction setupCompCommand(CLI::App& sub) {
  auto options = std::make_shared<CompOptions>();
  auto quiet = std::make_shared<bool>(false);
  auto verbose = std::make_shared<bool>(false);
  sub.add_option("input", options->input, "Multilayer OpenEXR (single- or multi-part, any writer)")
      ->required();
  sub.add_option("-o,--output", options->output,
                 "Output: .exr (keeps the input's pixel types, windows and metadata) or "
                 ".png/.jpg/.tif (through the OCIO display/view)")
      ->required();
  sub.add_option("--recipe", options->recipeFile,
                 "Recipe JSON; default: the recipe stored in the file (passforge/recipe), else "
                 "the sum of its lighting passes");
  sub.add_option("--gain", options->gains,
                 "PASS=STOPS or PASS=R,G,B: scale a layer as it is read (repeatable), e.g. "
                 "--gain diffuse=1 --gain key=1,0.9,0.8")
      ->take_all();
  sub.add_option("--display", options->display,
                 "OCIO display for image outputs (default: the config's, 'sRGB - Display')");
  sub.add_option("--view", options->view, "OCIO view for image outputs (default: the display's)");
  sub.add_option("--ocio", options->colorConfig,
                 "OCIO config (default: $OCIO, else the bundled config/passforge.ocio)");
  sub.add_option("--bits", options->bits,
                 "Bits per channel of image outputs: 8 or 16 "
                 "(default 8; 16 for TIFF)")
      ->transform(decimalInteger());
  addThreadsOption(sub, options->threads);
  sub.add_option("--strip-rows", options->stripRows,
                 "Scanlines processed at once (default: chosen from the file)")
      ->transform(decimalInteger())
      ->check(CLI::NonNegativeNumber);
  sub.add_flag("--force", options->force,
               "Allow -o to replace one of the files read (the input, a recipe's plate); "
               "without it that is refused");
  sub.add_flag("-q,--quiet", *quiet, "Print nothing on success");
  sub.add_flag("-v,--verbose", *verbose,
               "Also say where EXR reads or the write left the OpenEXRCore fast path for "
               "OpenImageIO, and why");
  sub.footer(
      "Reads only the channels the recipe uses, a strip of scanlines at a time, and writes the\n"
      "result atomically (nothing is left behind on failure). An output that is one of the\n"
      "inputs is refused unless --force.\n"
      "Exit codes: 0 success, 1 runtime failure (e.g. a full disk), 2 bad input (unreadable or\n"
      "non-EXR input, bad recipe, unknown layer, channel-count mismatch, an output that is an\n"
      "input or whose folder cannot be created); 130/143 interrupted by SIGINT/SIGTERM.");

  return [options, quiet, verbose] {
    options->progress = !*quiet;
    options->threads = workerThreads(options->threads, *quiet);
    createOutputFolder(options->output);  // a folder that cannot be made is bad input (exit 2)
    CompReport report = runComp(*options);
    if (*verbose) printFastPathNotes(report.fastPathNotes);
    if (!*quiet)
      // Channel and layer names come from the files (core/printable_text.h).
      fmt::print("{}", printableLines(
                           fmt::format("wrote {} ({}x{}, {}) with {}; read {}\n", options->output,
                                       report.width, report.height, fmt::join(report.channels, ","),
                                       report.recipeOrigin, fmt::join(report.layersRead, ", "))));
    return 0;
  };
}

}  // namespace pf
