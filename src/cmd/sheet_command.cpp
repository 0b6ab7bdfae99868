// passforge sheet IN.exr -o sheet.png: a labeled contact sheet of every layer.
#include <fmt/core.h>

#include <cstdio>
#include <memory>

#include "cmd/command.h"
#include "comp/contact_sheet.h"
#include "core/atomic_output.h"
#include "core/printable_text.h"
#include "core/thread_count.h"

namespace pf {

CommandAction setupSheetCommand(CLI::App& sub) {
  auto options = std::make_shared<SheetOptions>();
  auto quiet = std::make_shared<bool>(false);
  auto verbose = std::make_shared<bool>(false);
  sub.add_option("input", options->input, "Multilayer OpenEXR (single- or multi-part, any writer)")
      ->required();
  sub.add_option("-o,--output", options->output, "Sheet image: .png, .jpg or .tif")->required();
  sub.add_option("--display", options->display,
                 "OCIO display for lighting passes (default: the config's, 'sRGB - Display')");
  sub.add_option("--view", options->view, "OCIO view for lighting passes (default: the display's)");
  sub.add_option("--ocio", options->colorConfig,
                 "OCIO config (default: $OCIO, else the bundled config/passforge.ocio)");
  sub.add_option("--tile-width", options->tileWidth,
                 "Largest thumbnail width in pixels (default 320)")
      ->transform(decimalInteger())
      ->check(CLI::PositiveNumber);
  sub.add_option("--columns", options->columns, "Thumbnails per row (default: up to 4)")
      ->transform(decimalInteger())
      ->check(CLI::NonNegativeNumber);
  sub.add_option("--bits", options->bits, "8 or 16 bits per channel (default 8)")
      ->transform(decimalInteger());
  addThreadsOption(sub, options->threads);
  sub.add_flag("-q,--quiet", *quiet, "Print nothing on success");
  sub.add_flag("-v,--verbose", *verbose,
               "Also say where EXR reads left the OpenEXRCore fast path for OpenImageIO, and why");
  sub.footer(
      "One thumbnail per layer, labeled with its name, pass class and channels. Beauty, lighting\n"
      "and light-group passes go through the OCIO display/view; data and utility passes are\n"
      "remapped from their value range (printed in the label); id passes get a color per id.\n"
      "Exit codes: 0 success, 1 runtime failure, 2 unreadable input or bad option.");

  return [options, quiet, verbose] {
    options->progress = !*quiet;
    options->threads = workerThreads(options->threads, *quiet);
    createOutputFolder(options->output);  // a folder that cannot be made is bad input (exit 2)
    SheetReport report = runSheet(*options);
    if (*verbose) printFastPathNotes(report.fastPathNotes);
    if (!report.labeled)
      fmt::print(stderr,
                 "passforge: warning: no font could be loaded, the sheet has no labels "
                 "(install fonts-dejavu-core)\n");
    if (!*quiet)
      fmt::print("{}", printableLines(fmt::format("wrote {} ({}x{}, {} layers)\n", options->output,
                                                  report.width, report.height, report.layers)));
    return 0;
  };
}

}  // namespace pf
